#pragma once
// `gap --metrics`'s companions for people and plotting tools, all rendered from gap.json alone
// (gap/metrics_gap.h): report.md (the verdict, the metrics side by side before and after, every
// step's candidates), metrics.csv (one row per metric), metrics.png (z before and after) and
// scan.png (each scalar entry's chi-square across its range in the first step).
#include <filesystem>

#include <nlohmann/json.hpp>

namespace hongsim::gap {

void write_metrics_report(const std::filesystem::path& out_dir, const nlohmann::json& gap, bool plots);

}  // namespace hongsim::gap
