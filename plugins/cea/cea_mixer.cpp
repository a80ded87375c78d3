// CEA mixer plugin ("mixer: cea"): conventional elevon actuation. Thrust and roll by the two
// motors as in the SEA; pitch (symmetric deflection) and yaw (differential deflection) both
// by the elevons, pitch kept over yaw at the deflection limit. The math and the saturation
// handling are shared with the SEA plugin (plugins/common/mixer.h).

#include "common/plugin_glue.h"
#include "fsw/plugin_abi.h"

namespace {

using hongsim::mixer::ConfigReader;
using hongsim::mixer::MixerParams;


const char* const kConfigKeys[] = {
    "K_t",                   // N per unit throttle, thrust model slope near hover
    "C0",                    // throttle offset of the thrust model: T = K_t (C - C0)
    "L",                     // m, body-y distance of each rotor from the centre of mass
    "K_e",                   // N m of yaw per rad of elevon angle, per elevon
    "K_e_pitch",             // N m of pitch per rad of elevon angle, per elevon
    "elevon_max_deg",        // deg, hinge-angle limit
    "V_nominal",             // V, battery voltage at which K_t holds
    "battery_comp_nominal",  // 1: scale C by V_nominal / V_bat
    "battery_comp_max",      // largest compensation factor (and 1/it the smallest)
};

MixerParams parse(ConfigReader& r) {
  MixerParams p = hongsim::mixer::parse_common(r);
  p.effectiveness.K_a = 0.0;  // no swashplateless pitch
  p.effectiveness.K_ep = r.positive("K_e_pitch", 1e3, "N m per rad");
  p.battery_comp_amplitude = false;
  return p;
}

void* create(const hsConfig* config) { return hongsim::mixer::create_mixer(config, "cea", parse); }

const hsPlugin kPlugin = hongsim::mixer::mixer_descriptor("cea", kConfigKeys, create);

}  // namespace

extern "C" HS_PLUGIN_EXPORT const hsPlugin* hongsim_plugin(void) { return &kPlugin; }
