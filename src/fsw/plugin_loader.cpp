#include "fsw/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#ifndef HONGSIM_PLUGIN_DIR
#error "HONGSIM_PLUGIN_DIR must be defined by the build (the directory of the plugin .so files)"
#endif

namespace hongsim {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPrefix = "libhongsim_mixer_";
constexpr std::string_view kSuffix = ".so";

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::ostringstream os;
  for (std::size_t i = 0; i < items.size(); ++i) os << (i ? sep : "") << items[i];
  return os.str();
}

std::string join_paths(const std::vector<fs::path>& dirs) {
  std::vector<std::string> s;
  for (const auto& d : dirs) s.push_back(d.string());
  return join(s);
}

bool valid_name(std::string_view name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

void collect_error(void* context, const char* message) {
  static_cast<std::vector<std::string>*>(context)->push_back(message ? message : "(null)");
}

}  // namespace

struct MixerPlugin::Library {
  void* handle = nullptr;
  explicit Library(void* h) : handle(h) {}
  ~Library() { if (handle) dlclose(handle); }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
};

fs::path default_plugin_dir() { return fs::path(HONGSIM_PLUGIN_DIR); }

std::vector<fs::path> plugin_search_dirs(const std::vector<fs::path>& extra_dirs) {
  std::vector<fs::path> dirs = extra_dirs;
  dirs.push_back(default_plugin_dir());
  return dirs;
}

std::string mixer_library_file_name(std::string_view name) {
  return std::string(kPrefix) + std::string(name) + std::string(kSuffix);
}

std::vector<std::string> available_mixer_plugins(const std::vector<fs::path>& dirs) {
  std::set<std::string> names;
  for (const auto& dir : dirs) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      if (file.size() <= kPrefix.size() + kSuffix.size()) continue;
      if (file.compare(0, kPrefix.size(), kPrefix) != 0) continue;
      if (file.compare(file.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) continue;
      std::error_code ec2;
      if (!fs::is_regular_file(it->path(), ec2)) continue;
      names.insert(file.substr(kPrefix.size(), file.size() - kPrefix.size() - kSuffix.size()));
    }
  }
  return {names.begin(), names.end()};
}

PluginConfig plugin_config_from_model(const mjModel* m, std::string_view prefix) {
  PluginConfig config;
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string_view name(m->names + m->name_numericadr[i]);
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    if (m->numeric_size[i] != 1)
      throw std::runtime_error("plugin config: <custom> numeric '" + std::string(name) + "' has " +
                               std::to_string(m->numeric_size[i]) + " values, expected 1");
    config[std::string(name.substr(prefix.size()))] = m->numeric_data[m->numeric_adr[i]];
  }
  return config;
}

struct MixerPlugin::Opened {
  std::shared_ptr<Library> library;
  const hsPlugin* plugin;
  fs::path path;
  std::string name;  // as the plugin declares it
};

MixerPlugin::Opened MixerPlugin::open(const std::string& name, const std::vector<fs::path>& extra_dirs) {
  const bool by_path = name.find('/') != std::string::npos;
  fs::path path;
  if (by_path) {
    path = name;
    if (!fs::exists(path)) throw std::runtime_error("mixer plugin library " + name + " does not exist");
  } else {
    const std::vector<fs::path> dirs = plugin_search_dirs(extra_dirs);
    if (!valid_name(name))
      throw std::runtime_error("invalid mixer plugin name '" + name + "'; available: " +
                               join(available_mixer_plugins(dirs)));
    const std::string file = mixer_library_file_name(name);
    for (const auto& dir : dirs) {
      std::error_code ec;
      if (fs::is_regular_file(dir / file, ec)) { path = dir / file; break; }
    }
    if (path.empty()) {
      const std::vector<std::string> available = available_mixer_plugins(dirs);
      throw std::runtime_error("unknown mixer plugin '" + name + "' (no " + file + " in " +
                               join_paths(dirs) + "); available: " +
                               (available.empty() ? std::string("none") : join(available)));
    }
  }

  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw std::runtime_error("cannot load mixer plugin " + path.string() + ": " + (err ? err : "dlopen failed"));
  }
  auto library = std::make_shared<Library>(handle);
  dlerror();
  void* symbol = dlsym(handle, HS_PLUGIN_ENTRY_SYMBOL);
  if (!symbol)
    throw std::runtime_error(path.string() + " is not a hongsim plugin: it does not export " +
                             HS_PLUGIN_ENTRY_SYMBOL + "()");
  hsPluginEntry entry;
  static_assert(sizeof entry == sizeof symbol, "function and object pointers differ in size");
  std::memcpy(&entry, &symbol, sizeof entry);
  const hsPlugin* plugin = entry();
  if (!plugin) throw std::runtime_error(path.string() + ": " + HS_PLUGIN_ENTRY_SYMBOL + "() returned NULL");
  if (plugin->abi_version != HS_PLUGIN_ABI_VERSION)
    throw std::runtime_error(path.string() + ": plugin ABI version " + std::to_string(plugin->abi_version) +
                             ", this hongsim expects " + std::to_string(HS_PLUGIN_ABI_VERSION) +
                             " (rebuild the plugin against src/fsw/plugin_abi.h)");
  const std::string declared = plugin->name ? plugin->name : "";
  if (!plugin->create || !plugin->destroy || !plugin->step || plugin->n_config_keys < 0 ||
      (plugin->n_config_keys > 0 && !plugin->config_keys))
    throw std::runtime_error(path.string() + ": incomplete plugin descriptor '" + declared + "'");
  if (!by_path && declared != name)
    throw std::runtime_error(path.string() + " declares the plugin name '" + declared + "', expected '" + name + "'");
  return {std::move(library), plugin, path, declared};
}

std::vector<std::string> mixer_plugin_config_keys(const std::string& name, const std::vector<fs::path>& extra_dirs) {
  const MixerPlugin::Opened opened = MixerPlugin::open(name, extra_dirs);
  std::vector<std::string> keys;
  for (int i = 0; i < opened.plugin->n_config_keys; ++i)
    keys.emplace_back(opened.plugin->config_keys[i] ? opened.plugin->config_keys[i] : "");
  return keys;
}

MixerPlugin MixerPlugin::load(const std::string& name, const PluginConfig& config,
                              const std::vector<fs::path>& extra_dirs) {
  Opened opened = open(name, extra_dirs);
  const hsPlugin* plugin = opened.plugin;
  const std::string& declared = opened.name;

  // Configuration: exactly the declared keys.
  std::vector<std::string> keys;
  for (int i = 0; i < plugin->n_config_keys; ++i) keys.push_back(plugin->config_keys[i] ? plugin->config_keys[i] : "");
  std::vector<std::string> missing, unknown;
  for (const auto& k : keys)
    if (!config.count(k)) missing.push_back(k);
  for (const auto& [k, v] : config)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) unknown.push_back(k);
  if (!missing.empty() || !unknown.empty()) {
    std::string msg = "mixer plugin '" + declared + "':";
    if (!missing.empty()) msg += " missing config keys: " + join(missing) + ";";
    if (!unknown.empty()) msg += " unknown config keys: " + join(unknown) + ";";
    msg += " it takes: " + join(keys);
    throw std::runtime_error(msg);
  }
  std::vector<const char*> key_ptrs;
  std::vector<double> values;
  for (const auto& k : keys) {
    key_ptrs.push_back(k.c_str());
    values.push_back(config.at(k));
  }
  std::vector<std::string> errors;
  const hsConfig cfg{static_cast<int>(keys.size()), key_ptrs.data(), values.data(), collect_error, &errors};
  void* instance = plugin->create(&cfg);
  if (!instance)
    throw std::runtime_error("mixer plugin '" + declared + "' rejected its configuration: " +
                             (errors.empty() ? std::string("create() failed") : join(errors, "; ")));

  MixerPlugin p;
  p.library_ = std::move(opened.library);
  p.plugin_ = plugin;
  p.instance_ = instance;
  p.name_ = declared;
  p.path_ = opened.path;
  return p;
}

MixerPlugin::MixerPlugin(MixerPlugin&& other) noexcept
    : library_(std::move(other.library_)),
      plugin_(std::exchange(other.plugin_, nullptr)),
      instance_(std::exchange(other.instance_, nullptr)),
      name_(std::move(other.name_)),
      path_(std::move(other.path_)) {}

MixerPlugin& MixerPlugin::operator=(MixerPlugin&& other) noexcept {
  if (this != &other) {
    release();
    library_ = std::move(other.library_);
    plugin_ = std::exchange(other.plugin_, nullptr);
    instance_ = std::exchange(other.instance_, nullptr);
    name_ = std::move(other.name_);
    path_ = std::move(other.path_);
  }
  return *this;
}

MixerPlugin::~MixerPlugin() { release(); }

void MixerPlugin::release() noexcept {
  if (plugin_ && instance_) plugin_->destroy(instance_);  // before the library goes
  instance_ = nullptr;
  plugin_ = nullptr;
  library_.reset();
}

void MixerPlugin::reset() {
  if (plugin_->reset) plugin_->reset(instance_);
}

std::vector<std::string> MixerPlugin::config_keys() const {
  std::vector<std::string> keys;
  for (int i = 0; i < plugin_->n_config_keys; ++i) keys.emplace_back(plugin_->config_keys[i]);
  return keys;
}

}  // namespace hongsim
