#include "gap/effect_library.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/one_line.h"
#include "sim/model.h"
#include "sim/params.h"

namespace hongsim::gap {
namespace {

[[noreturn]] void fail(const std::filesystem::path& f, const YAML::Node& n, const std::string& msg) {
  std::ostringstream os;
  os << f.string();
  if (n.Mark().line >= 0) os << ":" << n.Mark().line + 1;
  os << ": " << msg;
  throw std::runtime_error(os.str());
}

std::string text(const std::filesystem::path& f, const YAML::Node& n, const std::string& key) {
  const YAML::Node v = n[key];
  if (!v || !v.IsScalar() || v.Scalar().empty()) fail(f, n, "entry needs a '" + key + "' text");
  return v.Scalar();
}

void check_keys(const std::filesystem::path& f, const YAML::Node& n, const std::set<std::string>& known) {
  for (const auto& kv : n)
    if (!known.count(kv.first.as<std::string>())) fail(f, kv.first, "unknown key '" + io::quoted(kv.first.as<std::string>()) + "'");
}

LibraryParameter read_parameter(const std::filesystem::path& f, const YAML::Node& n, const std::string& entry) {
  if (!n.IsMap()) fail(f, n, entry + ": a parameter must be a mapping {key, absent, range}");
  check_keys(f, n, {"key", "absent", "range", "fit", "components"});
  LibraryParameter p;
  p.key = text(f, n, "key");
  const ParamSpec* spec = find_param_spec(p.key);
  if (!spec) fail(f, n, entry + ": '" + p.key + "' is not a parameter of the simulator (src/sim/params.cpp)");
  if (!n["absent"]) fail(f, n, entry + ": " + p.key + " needs 'absent'");
  p.absent = overlay_values(n["absent"], f.string() + ": " + p.key + ".absent");
  if (spec->size > 0 && p.size() != spec->size)
    fail(f, n, entry + ": " + p.key + " has " + std::to_string(spec->size) + " components, 'absent' gives " +
                   std::to_string(p.size()));
  const YAML::Node r = n["range"];
  if (!r || !r.IsSequence() || r.size() != 2) fail(f, n, entry + ": " + p.key + " needs 'range: [lo, hi]'");
  p.lo = r[0].as<double>();
  p.hi = r[1].as<double>();
  if (!(p.lo < p.hi) || p.lo < spec->min || p.hi > spec->max) {
    std::ostringstream os;
    os << entry << ": " << p.key << " range [" << p.lo << ", " << p.hi << "] is empty or outside the simulator's ["
       << spec->min << ", " << spec->max << "]";
    fail(f, r, os.str());
  }
  for (double a : p.absent)
    if (a < p.lo || a > p.hi) fail(f, n, entry + ": " + p.key + ": absent value outside its range");
  if (n["fit"]) p.fit = n["fit"].as<bool>();
  if (const YAML::Node c = n["components"]) {
    if (!c.IsSequence() || c.size() == 0) fail(f, c, entry + ": " + p.key + ": 'components' is a list of component indices");
    for (const auto& i : c) {
      const int k = i.as<int>();
      if (k < 0 || k >= p.size() || std::count(p.components.begin(), p.components.end(), k))
        fail(f, i, entry + ": " + p.key + ": component " + std::to_string(k) + " repeated or not in 0.." +
                       std::to_string(p.size() - 1));
      p.components.push_back(k);
    }
  }
  return p;
}

}  // namespace

std::vector<int> LibraryParameter::fitted_components() const {
  if (!fit) return {};
  if (!components.empty()) return components;
  std::vector<int> all(absent.size());
  for (int i = 0; i < size(); ++i) all[i] = i;
  return all;
}

int LibraryEntry::fitted_size() const {
  int n = 0;
  for (const auto& p : parameters) n += static_cast<int>(p.fitted_components().size());
  return n;
}

const LibraryEntry& EffectLibrary::entry(const std::string& name) const {
  for (const auto& e : entries)
    if (e.name == name) return e;
  std::string known;
  for (const auto& e : entries) known += (known.empty() ? "" : ", ") + e.name;
  throw std::runtime_error(file.string() + ": no entry '" + name + "' (known: " + known + ")");
}

bool is_stand_experiment(const std::string& experiment) { return experiment.rfind("stand/", 0) == 0; }

std::filesystem::path bundled_library_path() { return std::filesystem::path(HONGSIM_SOURCE_DIR) / "gap" / "library.yaml"; }

EffectLibrary load_library(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ": cannot read the effect library: " + e.what());
  }
  EffectLibrary lib;
  lib.file = file;
  if (!root.IsMap() || !root["entries"] || !root["entries"].IsSequence())
    throw std::runtime_error(file.string() + ": an effect library is a mapping with an 'entries' list");
  check_keys(file, root, {"entries"});
  std::set<std::string> names;
  for (const auto& n : root["entries"]) {
    if (!n.IsMap()) fail(file, n, "an entry must be a mapping");
    check_keys(file, n, {"name", "description", "source", "parameters", "experiments", "separates", "not_identifiable"});
    LibraryEntry e;
    e.name = text(file, n, "name");
    if (!names.insert(e.name).second) fail(file, n, "entry '" + e.name + "' appears twice");
    e.description = text(file, n, "description");
    e.source = text(file, n, "source");
    e.separates = n["separates"] ? n["separates"].as<std::string>() : "";
    e.not_identifiable = n["not_identifiable"] ? n["not_identifiable"].as<std::string>() : "";
    if (!n["parameters"] || !n["parameters"].IsSequence() || n["parameters"].size() == 0)
      fail(file, n, e.name + ": needs a 'parameters' list");
    for (const auto& p : n["parameters"]) e.parameters.push_back(read_parameter(file, p, e.name));
    if (e.fitted_size() == 0) fail(file, n, e.name + ": no parameter to fit");
    if (!n["experiments"] || !n["experiments"].IsSequence() || n["experiments"].size() == 0)
      fail(file, n, e.name + ": needs an 'experiments' list");
    for (const auto& x : n["experiments"]) {
      e.experiments.push_back(x.as<std::string>());
      const auto path = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / e.experiments.back();
      if (!std::filesystem::exists(path)) fail(file, x, e.name + ": experiment not found: " + path.string());
    }
    lib.entries.push_back(std::move(e));
  }
  return lib;
}

EffectOverlay entry_overlay(const LibraryEntry& entry, const std::vector<double>& values) {
  if (static_cast<int>(values.size()) != entry.fitted_size())
    throw std::runtime_error(entry.name + ": " + std::to_string(values.size()) + " values for " +
                             std::to_string(entry.fitted_size()) + " fitted components");
  EffectOverlay o;
  std::size_t k = 0;
  for (const auto& p : entry.parameters) {
    if (!p.fit) continue;
    const auto [effect, key] = split_param_name(p.key);
    std::vector<double> v = p.absent;
    for (int i : p.fitted_components()) v[i] = values[k++];
    o[effect][key] = v;
  }
  return o;
}

std::vector<double> absent_values(const LibraryEntry& entry) {
  std::vector<double> v;
  for (const auto& p : entry.parameters)
    for (int i : p.fitted_components()) v.push_back(p.absent[i]);
  return v;
}

}  // namespace hongsim::gap
