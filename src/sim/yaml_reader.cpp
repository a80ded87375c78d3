#include "sim/yaml_reader.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/one_line.h"
#include "sim/model.h"

namespace hongsim {

MapReader::MapReader(const YAML::Node& node, std::string file, std::string where)
    : node_(node), file_(std::move(file)), where_(std::move(where)) {
  if (!node_.IsMap()) fail(node_, where_.empty() ? "expected a mapping" : "'" + where_ + "' must be a mapping");
}

void MapReader::fail(const YAML::Node& at, const std::string& msg) const {
  std::ostringstream os;
  os << file_;
  if (at.Mark().line >= 0) os << ":" << at.Mark().line + 1;
  os << ": " << msg;
  throw std::runtime_error(os.str());
}

double MapReader::number(const std::string& key, double fallback, double lo, double hi) {
  if (!has(key)) return fallback;
  const YAML::Node n = lookup(key);
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, "key '" + key_path(key) + "': expected a number, got '" + (n.IsScalar() ? io::quoted(n.Scalar()) : "a collection") + "'");
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream os;
    os << "key '" << key_path(key) << "' = " << v << " is out of range [" << lo << ", " << hi << "]";
    fail(n, os.str());
  }
  return v;
}

std::string MapReader::text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed) {
  if (!has(key)) return fallback;
  const YAML::Node n = lookup(key);
  if (!n.IsScalar()) fail(n, "key '" + key_path(key) + "': expected a string");
  const std::string v = n.Scalar();
  if (!allowed.empty() && !allowed.count(v)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(n, "key '" + key_path(key) + "' = '" + io::quoted(v) + "': expected one of " + list);
  }
  return v;
}

bool MapReader::flag(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  try {
    return lookup(key).as<bool>();
  } catch (const YAML::Exception&) {
    fail(lookup(key), "key '" + key_path(key) + "': expected true or false");
  }
}

std::array<double, 3> MapReader::vec3(const std::string& key, std::array<double, 3> fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = lookup(key);
  if (!n.IsSequence() || n.size() != 3) fail(n, "key '" + key_path(key) + "': expected [x, y, z]");
  std::array<double, 3> v;
  for (int i = 0; i < 3; ++i) {
    try {
      v[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(n[i], "key '" + key_path(key) + "': expected numbers");
    }
  }
  return v;
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!known_.count(k)) {
      std::string list;
      for (const auto& a : known_) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, "unknown key '" + key_path(k) + "' (known here: " + list + ")");
    }
  }
}

std::map<std::string, double> number_map(MapReader& parent, const std::string& key) {
  std::map<std::string, double> out;
  if (!parent.has(key)) return out;
  MapReader r(parent.get(key), parent.file(), parent.key_path(key));
  for (const auto& kv : parent.get(key)) {
    const std::string k = kv.first.as<std::string>();
    out[k] = r.number(k, 0);
  }
  r.finish();
  return out;
}

EffectOverlay read_inline_effects(MapReader& parent, const std::string& key) {
  EffectOverlay out;
  if (!parent.has(key)) return out;
  const std::string& f = parent.file();
  MapReader effects(parent.get(key), f, parent.key_path(key));
  for (const auto& kv : parent.get(key)) {
    const std::string name = kv.first.as<std::string>();
    MapReader params(effects.get(name), f, effects.key_path(name));
    for (const auto& p : kv.second) {
      const std::string param = p.first.as<std::string>();
      try {
        out[name][param] = overlay_values(params.get(param), params.key_path(param));
      } catch (const std::runtime_error& e) {
        params.fail(p.second, e.what());
      }
    }
    params.finish();
  }
  effects.finish();
  return out;
}

bool path_exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec) && !ec;
}

std::filesystem::path resolve_data_path(const std::filesystem::path& data_dir, const std::string& p) {
  const std::filesystem::path candidate = data_dir / p;
  if (std::filesystem::path(p).is_absolute() || path_exists(candidate)) return candidate;
  return bundled_model(p);
}

YAML::Node load_yaml_mapping(const std::filesystem::path& file, const std::string& what) {
  const std::string f = io::quoted(file.string(), 240);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(f + ": cannot read " + what + " file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(f + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
  } catch (const std::exception& e) {  // e.g. a directory: the stream's own error, without the file
    throw std::runtime_error(f + ": cannot read " + what + " file (" + e.what() + ")");
  }
  if (!root.IsMap()) throw std::runtime_error(f + ": a " + what + " must be a YAML mapping");
  return root;
}

std::vector<std::string> string_list(MapReader& r, const std::string& key) {
  std::vector<std::string> out;
  if (!r.has(key)) return out;
  const YAML::Node n = r.get(key);
  if (!n.IsSequence()) r.fail(n, "key '" + r.key_path(key) + "': expected a list of strings");
  for (const auto& x : n) {
    if (!x.IsScalar()) r.fail(x, "key '" + r.key_path(key) + "': expected a list of strings");
    out.push_back(x.Scalar());
  }
  return out;
}

std::vector<std::filesystem::path> overlay_file_list(MapReader& r, const std::string& key, const std::filesystem::path& data_dir) {
  std::vector<std::filesystem::path> out;
  if (!r.has(key)) return out;
  const YAML::Node list = r.get(key);
  if (!list.IsSequence()) r.fail(list, "key '" + r.key_path(key) + "': expected a list of overlay files");
  for (const auto& n : list) {
    if (!n.IsScalar()) r.fail(n, "key '" + r.key_path(key) + "': expected file names");
    out.push_back(resolve_data_path(data_dir, n.Scalar()));
    if (!path_exists(out.back())) r.fail(n, "overlay file not found: " + io::quoted(out.back().string(), 240));
  }
  return out;
}

void apply_override(YAML::Node& root, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::runtime_error("--set '" + assignment + "': expected KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value = YAML::Load(assignment.substr(eq + 1));
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  // effects.<effect>.<parameter>: a parameter's own name may hold dots (wing_aero.wing.chord).
  if (parts.size() > 3 && parts[0] == "effects") {
    for (std::size_t i = 3; i < parts.size(); ++i) parts[2] += "." + parts[i];
    parts.resize(3);
  }
  // Walk down with fresh handles: yaml-cpp node assignment would rebind, not replace.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next && !next.IsMap())
      throw std::runtime_error(file + ": --set " + key + ": '" + parts[i] + "' is not a mapping");
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
}

}  // namespace hongsim
