#pragma once
// The simulator's side of measured metrics (gap/measured_metrics.h): every metric computed on
// the nominal model with an extra overlay. Stand metrics share one virtual stand
// (stand/stand_rig.h): each distinct operating point is measured once, as the stand sweep
// measures K_a and gamma0 (stand/quasi_steady_calibration.h, measure_stand_cyclic). Run
// metrics fly each distinct scenario (with its --set overrides) once, with its own seed, and
// read the metric from its metrics (sim/metrics.h). An evaluation depends only on its inputs,
// so evaluations run in parallel.
#include <filesystem>
#include <vector>

#include "gap/measured_metrics.h"
#include "sim/model.h"
#include "sim/model_overlay.h"
#include "sim/scenario.h"

namespace hongsim::gap {

class MetricModel {
 public:
  // `nominal`: the --model overlays, over the stand model's and the scenarios' own. Throws if a
  // scenario lacks the metric a measured metric names, or if an overlay key is in none of the
  // models.
  MetricModel(MeasuredMetrics metrics, EffectOverlay nominal);

  const MeasuredMetrics& metrics() const { return metrics_; }
  // The nominal models the metrics are computed on (the stand's, then each scenario's): where
  // a library entry's parameters and baselines are looked up.
  std::vector<const mjModel*> models() const;

  // Every metric's simulated value, in the file's order, with `extra` over the nominal model;
  // with `only`, just those metrics (the others NaN, and no stand point or flight run for
  // them: a fit's evaluations skip the held-out flights). `work` receives the runs' files.
  // Throws std::runtime_error naming the metric if a run diverges or a metric is not reached.
  std::vector<double> evaluate(const EffectOverlay& extra, const std::filesystem::path& work,
                               const std::vector<int>* only = nullptr) const;

  // measured - simulated, in the metric's units; an absolute stand gamma0 wrapped to (-180, 180].
  double residual(int metric, double simulated) const;

 private:
  std::vector<double> evaluate_stand(const EffectOverlay& extra, const std::vector<bool>& wanted) const;
  MeasuredMetrics metrics_;
  EffectOverlay nominal_;
  ModelPtr stand_model_;
  struct Flight { Scenario scenario; ModelPtr model; };
  std::vector<Flight> flights_;  // one per distinct (scenario, sets)
  std::vector<int> flight_of_;   // per metric, index into flights_ (-1: a stand metric)
};

// The part of `overlay` whose parameters `m` has (a stand model carries no airframe).
EffectOverlay overlay_on(const mjModel* m, const EffectOverlay& overlay);

}  // namespace hongsim::gap
