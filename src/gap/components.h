#pragma once
// The fitted components of a library's entries on a given model: what the workflows
// (gap/gap_workflow.h on logs, gap/metrics_gap.h on measured metrics) probe and fit, and the
// overlay that sets some of them.
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "gap/effect_library.h"
#include "sim/model_overlay.h"

namespace hongsim::gap {

// One fitted component of a library entry.
struct Component {
  int entry;         // index into the library's entries
  std::string key;   // parameter name
  int index;         // component within the parameter, -1 for a scalar parameter
  double lo, hi;
  std::vector<double> parameter_baseline;  // the model's values of every component of the parameter
  double baseline() const { return parameter_baseline.at(index < 0 ? 0 : index); }
  std::string label() const { return key + (index >= 0 ? "[" + std::to_string(index) + "]" : ""); }
};

// The components of every entry, baselines from the first of `models` that has the parameter.
// An entry whose parameters none of the models has (the stand carries no elevons and no
// airframe) cannot act on the experiment: with `skip_missing` it is dropped from `lib` and its
// name put in `skipped`, else it is an error in the library.
std::vector<Component> library_components(EffectLibrary& lib, const std::vector<const mjModel*>& models, bool skip_missing,
                                          std::vector<std::string>* skipped);

// Overlay setting the components `use` to `theta` (the other components of the same parameters
// at their baselines; parameters none of `use` touches left out).
EffectOverlay components_overlay(const std::vector<Component>& comps, const std::vector<int>& use,
                                 const std::vector<double>& theta);

}  // namespace hongsim::gap
