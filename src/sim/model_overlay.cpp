#include "sim/model_overlay.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/one_line.h"
#include "sim/params.h"

namespace hongsim {

void apply_overlay(mjModel* m, const EffectOverlay& overlay, const std::string& source) {
  for (const auto& [effect, params] : overlay) {
    if (!has_effect_params(m, effect))
      throw std::runtime_error(source + ": effect '" + effect + "' is not part of this model");
    for (const auto& [key, values] : params) {
      try {
        set_param(m, effect + "." + key, values);
      } catch (const std::exception& e) {
        throw std::runtime_error(source + ": " + e.what());
      }
    }
  }
}

std::vector<double> overlay_values(const YAML::Node& n, const std::string& where) {
  auto scalar = [&](const YAML::Node& s) {
    if (!s.IsScalar()) throw std::runtime_error(where + ": expected a number or a list of numbers");
    try {
      return s.as<double>();
    } catch (const YAML::Exception&) {
      try {
        return s.as<bool>() ? 1.0 : 0.0;
      } catch (const YAML::Exception&) {
        throw std::runtime_error(where + ": expected a number, got '" + s.Scalar() + "'");
      }
    }
  };
  std::vector<double> v;
  if (n.IsSequence()) {
    for (const auto& e : n) v.push_back(scalar(e));
    if (v.empty()) throw std::runtime_error(where + ": empty list");
  } else {
    v.push_back(scalar(n));
  }
  return v;
}

std::pair<std::string, std::string> split_param_name(const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
    throw std::runtime_error("parameter name '" + name + "' is not <effect>.<parameter>");
  return {name.substr(0, dot), name.substr(dot + 1)};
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
  if (!root.IsMap()) throw std::runtime_error(f + ": an overlay must be a YAML mapping with 'effects'");
  for (const auto& kv : root)
    if (kv.first.as<std::string>() != "effects")
      throw std::runtime_error(line(kv.first) + "unknown key '" + io::quoted(kv.first.as<std::string>()) +
                               "' (an overlay has 'effects')");
  EffectOverlay out;
  const YAML::Node effects = root["effects"];
  if (effects && !effects.IsMap()) throw std::runtime_error(line(effects) + "'effects' must be a mapping");
  for (const auto& effect : effects) {
    const std::string name = effect.first.as<std::string>();
    if (!effect.second.IsMap()) throw std::runtime_error(line(effect.second) + "effect '" + name + "' must be a mapping");
    for (const auto& p : effect.second) {
      const std::string key = p.first.as<std::string>();
      out[name][key] = overlay_values(p.second, line(p.second) + name + "." + key);
    }
  }
  return out;
}

void write_overlay_file(const std::filesystem::path& file, const EffectOverlay& overlay, const std::string& comment) {
  std::ostringstream os;
  os.precision(17);
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) os << "# " << l << "\n";
  // An empty overlay (a null case, a "none" verdict) must still read back: a bare "effects:"
  // is a YAML null, which read_overlay_file refuses as not a mapping.
  os << (overlay.empty() ? "effects: {}\n" : "effects:\n");
  for (const auto& [effect, params] : overlay) {
    os << "  " << effect << ":\n";
    for (const auto& [key, values] : params) {
      os << "    " << key << ": ";
      if (values.size() == 1) {
        os << values[0] << "\n";
      } else {
        os << "[";
        for (std::size_t i = 0; i < values.size(); ++i) os << (i ? ", " : "") << values[i];
        os << "]\n";
      }
    }
  }
  io::write_file_atomically(file, os.str());
}

void apply_overlay_file(mjModel* m, const std::filesystem::path& file) {
  apply_overlay(m, read_overlay_file(file), file.string());
}

}  // namespace hongsim
