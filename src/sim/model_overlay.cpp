#include "sim/model_overlay.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "sim/params.h"

namespace hongsim {

void apply_overlay(mjModel* m, const EffectOverlay& overlay, const std::string& source) {
  for (const auto& [effect, params] : overlay) {
    if (!has_effect_params(m, effect))
      throw std::runtime_error(source + ": effect '" + effect + "' is not part of this model");
    for (const auto& [key, value] : params) {
      try {
        set_param(m, effect + "." + key, {value});
      } catch (const std::exception& e) {
        throw std::runtime_error(source + ": " + e.what());
      }
    }
  }
}

EffectOverlay read_overlay_file(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ": cannot read overlay: " + e.what());
  }
  const std::string f = file.string();
  auto line = [&](const YAML::Node& n) { return f + ":" + std::to_string(n.Mark().line + 1) + ": "; };
  for (const auto& kv : root)
    if (kv.first.as<std::string>() != "effects")
      throw std::runtime_error(line(kv.first) + "unknown key '" + kv.first.as<std::string>() + "' (an overlay has 'effects')");
  EffectOverlay out;
  for (const auto& effect : root["effects"]) {
    const std::string name = effect.first.as<std::string>();
    if (!effect.second.IsMap()) throw std::runtime_error(line(effect.second) + "effect '" + name + "' must be a mapping");
    for (const auto& p : effect.second) {
      double v;
      try {
        v = p.second.as<double>();
      } catch (const YAML::Exception&) {
        try {
          v = p.second.as<bool>() ? 1.0 : 0.0;
        } catch (const YAML::Exception&) {
          throw std::runtime_error(line(p.second) + name + "." + p.first.as<std::string>() + ": expected a number");
        }
      }
      out[name][p.first.as<std::string>()] = v;
    }
  }
  return out;
}

void apply_overlay_file(mjModel* m, const std::filesystem::path& file) {
  apply_overlay(m, read_overlay_file(file), file.string());
}

}  // namespace hongsim
