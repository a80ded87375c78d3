// SEA mixer plugin ("mixer: sea"): swashplateless-elevon actuation, paper eq. (1)-(3).
// Thrust and roll by the two motors' nominal throttles C_i, pitch by the swashplateless
// amplitude A and phase phi in {0, pi} (thrust excess at body +x gives +tau_y), yaw by the
// elevons (delta_1 = delta_2). The math and the saturation handling are shared with the CEA
// plugin (plugins/common/mixer.h); only the effectiveness differs.
#include <cmath>

#include "common/plugin_glue.h"
#include "fsw/plugin_abi.h"

namespace {

using hongsim::mixer::ConfigReader;
using hongsim::mixer::MixerParams;

constexpr double kDeg = M_PI / 180.0;

const char* const kConfigKeys[] = {
    "K_t",                     // N per unit throttle, thrust model slope near hover
    "C0",                      // throttle offset of the thrust model: T = K_t (C - C0)
    "L",                       // m, body-y distance of each rotor from the centre of mass
    "K_a",                     // N m per unit amplitude (hongsim stand: K_a_Nm)
    "gamma0_deg",              // deg, lag compensation (hongsim stand: gamma0_deg)
    "A_max",                   // amplitude limit (throttle), the rotor's linear range
    "A_deadzone",              // amplitude below which no modulation is commanded
    "K_e",                     // N m of yaw per rad of elevon angle, per elevon
    "elevon_max_deg",          // deg, hinge-angle limit
    "V_nominal",               // V, battery voltage at which K_t and K_a hold
    "battery_comp_amplitude",  // 1: scale A by V_nominal / V_bat (PULSAR)
    "battery_comp_nominal",    // 1: scale C too
    "battery_comp_max",        // largest compensation factor (and 1/it the smallest)
};

MixerParams parse(ConfigReader& r) {
  MixerParams p = hongsim::mixer::parse_common(r);
  p.effectiveness.K_a = r.positive("K_a", 1e3, "N m per unit amplitude");
  p.gamma0_rad = r.number("gamma0_deg", -360.0, 360.0, false, "deg") * kDeg;
  p.A_max = r.positive("A_max", 0.5, "throttle");
  p.A_deadzone = r.number("A_deadzone", 0.0, 0.1, false, "throttle");
  p.effectiveness.K_ep = 0.0;  // paper eq. (1); delta_1 = delta_2 cancels it anyway
  p.battery_comp_amplitude = r.flag("battery_comp_amplitude");
  if (r.ok() && p.A_deadzone >= p.A_max) r.fail("A_deadzone must be below A_max");
  return p;
}

void* create(const hsConfig* config) { return hongsim::mixer::create_mixer(config, "sea", parse); }

const hsPlugin kPlugin = hongsim::mixer::mixer_descriptor("sea", kConfigKeys, create);

}  // namespace

extern "C" HS_PLUGIN_EXPORT const hsPlugin* hongsim_plugin(void) { return &kPlugin; }
