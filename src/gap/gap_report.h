#pragma once
// gap.json's companion for people: DIR/report.md opening with the verdict, and its plots
// (measured vs model before/after, the residual against the regressor that localises it,
// the ranking).
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gap/channels.h"
#include "gap/localise.h"

namespace hongsim::gap {

struct RankedEntry {
  std::string name;
  double score, confidence;
  bool selected;
};

struct ReportInputs {
  std::filesystem::path out_dir;
  nlohmann::json json;                // gap.json
  std::vector<RankedEntry> ranked;
  std::vector<LocalisedChannel> localised;
  std::vector<double> test_grid;      // held-out data: time and channels (rows x channels)
  Eigen::MatrixXd measured, before, after;
  std::vector<ChannelInfo> channel_info;  // the experiment's channels
  std::vector<int> channels;          // channels to plot, most significant first
  bool plots = true;
};

void write_gap_report(const ReportInputs& in);

}  // namespace hongsim::gap
