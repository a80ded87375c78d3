#pragma once
// The strict YAML reading that data files share (scenarios, stand protocols): a mapping
// reader that remembers which keys were asked for so the rest can be rejected, typed and
// range-checked values, --set KEY=VALUE overrides, inline effect overlays and model paths.
// Every error is one line naming the file, the line and the key.
#include <yaml-cpp/yaml.h>

#include "io/one_line.h"

#include <array>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sim/model_overlay.h"

namespace hongsim {

class MapReader {
 public:
  // `where` is the mapping's dotted key path in the document ("" for the root).
  MapReader(const YAML::Node& node, std::string file, std::string where);

  [[noreturn]] void fail(const YAML::Node& at, const std::string& msg) const;

  // For messages: the dotted path to `key`, as input quoted in a message (io::quoted).
  std::string key_path(const std::string& key) const { return io::quoted(where_.empty() ? key : where_ + "." + key, 120); }
  bool has(const std::string& key) { known_.insert(key); return static_cast<bool>(lookup(key)); }
  YAML::Node get(const std::string& key) { known_.insert(key); return lookup(key); }

  double number(const std::string& key, double fallback, double lo = -1e300, double hi = 1e300);
  std::string text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed = {});
  bool flag(const std::string& key, bool fallback);
  std::array<double, 3> vec3(const std::string& key, std::array<double, 3> fallback);

  // Rejects keys nobody asked for.
  void finish() const;

  const std::string& file() const { return file_; }

 private:
  // Always through a const node: yaml-cpp's non-const operator[] inserts a missing key into the
  // map, which invalidates a loop over it (a use-after-free fuzz_scenario found).
  YAML::Node lookup(const std::string& key) const {
    const YAML::Node& n = node_;
    return n[key];
  }
  YAML::Node node_;
  std::string file_, where_;
  std::set<std::string> known_;
};

// A data file's root mapping; `what` names the kind in errors ("scenario", "stand protocol"):
// unreadable, a YAML error (with its line) or not a mapping is one line naming the file.
YAML::Node load_yaml_mapping(const std::filesystem::path& file, const std::string& what);

// A list of strings (`set: [duration=5]`); empty if the key is absent.
std::vector<std::string> string_list(MapReader& r, const std::string& key);

// A list of overlay files (`overlays: [a.yaml]`), resolved as resolve_data_path does; each
// must exist.
std::vector<std::filesystem::path> overlay_file_list(MapReader& r, const std::string& key, const std::filesystem::path& data_dir);

// A mapping of names to numbers (`control:`, `mixer:`); empty if the key is absent.
std::map<std::string, double> number_map(MapReader& parent, const std::string& key);

// An inline overlay (`effects: {esc_lag: {tau_s: 0.02}}`); empty if the key is absent.
EffectOverlay read_inline_effects(MapReader& parent, const std::string& key);

// A model or overlay path: relative to the data file's folder, else the bundled mjcf/ folder.
// A path an input file named exists (any text: a name too long for the filesystem or one it
// cannot look at is "not there", never an exception quoting it).
bool path_exists(const std::filesystem::path& p);
std::filesystem::path resolve_data_path(const std::filesystem::path& data_dir, const std::string& p);

// Applies one --set KEY=VALUE to the document; KEY is a dotted path (effects.<effect>.<param>
// keeps the dots of the parameter's own name).
void apply_override(YAML::Node& root, const std::string& assignment, const std::string& file);

}  // namespace hongsim
