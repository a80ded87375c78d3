#pragma once
// Loads flight-software plugins (src/fsw/plugin_abi.h) by name: `sea` is the shared library
// libhongsim_mixer_sea.so, searched for in the extra directories given (in order), then in
// the build's plugin directory HONGSIM_PLUGIN_DIR. A name containing '/' is a path to the
// library itself. Every failure throws std::runtime_error with a one-line reason:
//   - unknown name: lists the plugins available in the searched directories;
//   - not a plugin / no entry point / ABI version mismatch / name mismatch;
//   - configuration: the keys the plugin declares that are missing, keys it does not know,
//     and the plugin's own complaints about values.
// MixerPlugin owns the library handle and the instance (RAII, move-only).
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "fsw/plugin_abi.h"

namespace hongsim {

using PluginConfig = std::map<std::string, double>;

// The build's plugin directory (compile definition HONGSIM_PLUGIN_DIR).
std::filesystem::path default_plugin_dir();
// extra_dirs in order, then default_plugin_dir().
std::vector<std::filesystem::path> plugin_search_dirs(const std::vector<std::filesystem::path>& extra_dirs = {});
// "sea" -> "libhongsim_mixer_sea.so".
std::string mixer_library_file_name(std::string_view name);
// Names of the mixer plugins found in the directories (sorted, unique).
std::vector<std::string> available_mixer_plugins(const std::vector<std::filesystem::path>& dirs);

// The config keys the named mixer plugin declares (opens the library; creates nothing), so a
// host can pick exactly those from a larger set. Same errors as MixerPlugin::load.
std::vector<std::string> mixer_plugin_config_keys(const std::string& name,
                                                  const std::vector<std::filesystem::path>& extra_dirs = {});

// Configuration from the model's <custom> numerics named `prefix` + key (e.g. "mixer.K_t"),
// scalars only; the scenario's values are merged over it by the caller.
PluginConfig plugin_config_from_model(const mjModel* m, std::string_view prefix);

class MixerPlugin {
 public:
  static MixerPlugin load(const std::string& name, const PluginConfig& config,
                          const std::vector<std::filesystem::path>& extra_dirs = {});

  MixerPlugin(MixerPlugin&& other) noexcept;
  MixerPlugin& operator=(MixerPlugin&& other) noexcept;
  MixerPlugin(const MixerPlugin&) = delete;
  MixerPlugin& operator=(const MixerPlugin&) = delete;
  ~MixerPlugin();

  void reset();
  // One mixer tick; no allocation (as long as the plugin keeps the ABI's promise).
  void step(const hsMixerInput& input, hsMixerOutput& output) {
    plugin_->step(instance_, &input, &output);
  }

  const std::string& name() const { return name_; }
  const std::filesystem::path& library_path() const { return path_; }
  std::vector<std::string> config_keys() const;
  const hsPlugin& descriptor() const { return *plugin_; }

 private:
  struct Library;  // dlopen handle
  struct Opened;   // a library whose descriptor passed the checks
  static Opened open(const std::string& name, const std::vector<std::filesystem::path>& extra_dirs);
  friend std::vector<std::string> mixer_plugin_config_keys(const std::string&,
                                                           const std::vector<std::filesystem::path>&);
  MixerPlugin() = default;
  void release() noexcept;

  std::shared_ptr<Library> library_;
  const hsPlugin* plugin_ = nullptr;
  void* instance_ = nullptr;
  std::string name_;
  std::filesystem::path path_;
};

}  // namespace hongsim
