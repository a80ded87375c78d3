#pragma once
// Plumbing shared by the mixer plugins: reading and range-checking the configuration
// (errors go back to the host through hsConfigError, naming key, value and valid range),
// and the C entry points around a DualRotorElevonMixer. No C++ exception crosses the ABI.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "mixer.h"
#include "fsw/plugin_abi.h"

namespace hongsim::mixer {

class ConfigReader {
 public:
  ConfigReader(const hsConfig* config, const char* plugin) : config_(config), plugin_(plugin) {}

  // A finite value in [lo, hi] (open at lo if lo_open); reports and returns lo otherwise.
  double number(const char* key, double lo, double hi, bool lo_open, const char* unit) {
    double v = 0;
    if (!hsConfigGet(config_, key, &v)) {
      fail(std::string("missing config key '") + key + "'");
      return lo;
    }
    const bool below = lo_open ? !(v > lo) : !(v >= lo);
    if (!std::isfinite(v) || below || !(v <= hi)) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s = %g is out of range %c%g, %g] (%s)", key, v,
                    lo_open ? '(' : '[', lo, hi, unit);
      fail(buf);
      return lo;
    }
    return v;
  }
  double positive(const char* key, double hi, const char* unit) { return number(key, 0, hi, true, unit); }
  // A switch: exactly 0 or 1.
  bool flag(const char* key) {
    double v = 0;
    if (!hsConfigGet(config_, key, &v)) {
      fail(std::string("missing config key '") + key + "'");
      return false;
    }
    if (v != 0.0 && v != 1.0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s = %g must be 0 or 1 (switch)", key, v);
      fail(buf);
    }
    return v == 1.0;
  }
  void fail(const std::string& message) {
    ok_ = false;
    hsConfigError(config_, (std::string(plugin_) + ": " + message).c_str());
  }
  bool ok() const { return ok_; }

 private:
  const hsConfig* config_;
  const char* plugin_;
  bool ok_ = true;
};

// The keys both mixers share: the thrust model, the rotor arm, the yaw effectiveness of the
// elevons, their limit and the battery compensation of the nominal throttle.
inline MixerParams parse_common(ConfigReader& r) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  MixerParams p;
  p.effectiveness.K_t = r.positive("K_t", 1e3, "N per unit throttle");
  p.C0 = r.number("C0", 0.0, 0.95, false, "throttle");
  p.effectiveness.L = r.positive("L", 5.0, "m");
  p.effectiveness.K_e = r.positive("K_e", 1e3, "N m per rad");
  p.elevon_max_rad = r.positive("elevon_max_deg", 90.0, "deg") * kDeg;
  p.V_nominal = r.positive("V_nominal", 100.0, "V");
  p.battery_comp_nominal = r.flag("battery_comp_nominal");
  p.battery_comp_max = r.number("battery_comp_max", 1.0, 2.0, false, "factor");
  return p;
}

// create(): parse(ConfigReader&) -> MixerParams.
template <class Parse>
void* create_mixer(const hsConfig* config, const char* plugin, Parse parse) noexcept {
  try {
    ConfigReader reader(config, plugin);
    const MixerParams params = parse(reader);
    if (!reader.ok()) return nullptr;
    auto* mixer = new DualRotorElevonMixer;
    if (!mixer->configure(params)) {
      reader.fail("the effectiveness matrix is rank deficient");
      delete mixer;
      return nullptr;
    }
    return mixer;
  } catch (const std::exception& e) {
    hsConfigError(config, (std::string(plugin) + ": " + e.what()).c_str());
  } catch (...) {
    hsConfigError(config, "unknown error in create");
  }
  return nullptr;
}

inline void destroy_mixer(void* instance) { delete static_cast<DualRotorElevonMixer*>(instance); }
inline void reset_mixer(void* instance) { static_cast<DualRotorElevonMixer*>(instance)->reset(); }
inline void step_mixer(void* instance, const hsMixerInput* in, hsMixerOutput* out) {
  static_cast<const DualRotorElevonMixer*>(instance)->step(*in, *out);
}

// The descriptor of a DualRotorElevonMixer plugin: only the name, the keys and the parser
// (inside `create`) differ between SEA and CEA.
template <std::size_t N>
constexpr hsPlugin mixer_descriptor(const char* name, const char* const (&keys)[N],
                                    void* (*create)(const hsConfig*)) {
  return {HS_PLUGIN_ABI_VERSION, name, keys, static_cast<int>(N), create, destroy_mixer, reset_mixer, step_mixer};
}

}  // namespace hongsim::mixer
