#include "gap/components.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "sim/params.h"

namespace hongsim::gap {

std::vector<Component> library_components(EffectLibrary& lib, const std::vector<const mjModel*>& models, bool skip_missing,
                                          std::vector<std::string>* skipped) {
  auto model_with = [&](const std::string& key) -> const mjModel* {
    for (const mjModel* m : models)
      if (has_param(m, key)) return m;
    return nullptr;
  };
  std::vector<LibraryEntry> kept;
  for (const auto& e : lib.entries) {
    bool has_all = true;
    for (const auto& p : e.parameters) has_all = has_all && model_with(p.key);
    if (has_all || !skip_missing) kept.push_back(e);
    else skipped->push_back(e.name);
  }
  lib.entries = kept;
  std::vector<Component> out;
  for (int e = 0; e < static_cast<int>(lib.entries.size()); ++e)
    for (const auto& p : lib.entries[e].parameters) {
      const mjModel* m = model_with(p.key);
      if (!m)
        throw std::runtime_error(lib.file.string() + ": entry '" + lib.entries[e].name + "': the model has no parameter '" +
                                 p.key + "'");
      const auto v = param_vector(m, p.key);
      for (int i : p.fitted_components()) out.push_back({e, p.key, p.size() > 1 ? i : -1, p.lo, p.hi, v});
    }
  return out;
}

EffectOverlay components_overlay(const std::vector<Component>& comps, const std::vector<int>& use,
                                 const std::vector<double>& theta) {
  std::map<std::string, std::vector<double>> values;
  for (const auto& c : comps) values[c.key] = c.parameter_baseline;
  std::map<std::string, bool> touched;
  for (std::size_t k = 0; k < use.size(); ++k) {
    const Component& c = comps[use[k]];
    values[c.key][c.index < 0 ? 0 : c.index] = theta[k];
    touched[c.key] = true;
  }
  EffectOverlay o;
  for (const auto& [key, v] : values) {
    if (!touched.count(key)) continue;
    const auto [effect, param] = split_param_name(key);
    o[effect][param] = v;
  }
  return o;
}

}  // namespace hongsim::gap
