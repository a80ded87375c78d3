#include "physics/rotor_slipstreams.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "physics/rotor_aero.h"
#include "physics/rotor_geometry.h"

namespace hongsim {

SlipstreamSample RotorSlipstreams::sample(const PropwashParams& p, const double p_W[3], const double span_W[3],
                                          double width_m, bool with_swirl) const {
  SlipstreamSample out{0.0, {0, 0, 0}};
  for (int i = 0; i < count; ++i) {
    const SlipstreamSample s = sample_slipstream(p, tubes[i], p_W, span_W, width_m, with_swirl);
    if (s.fraction <= 0) continue;
    out.fraction += s.fraction;
    for (int k = 0; k < 3; ++k) out.dv_W[k] += s.fraction * s.dv_W[k];
  }
  if (out.fraction > 0) {
    const double inv = 1.0 / out.fraction;
    for (int k = 0; k < 3; ++k) out.dv_W[k] *= inv;
    out.fraction = std::min(out.fraction, 1.0);
  }
  return out;
}

RotorSlipstreams current_slipstreams(const mjModel* m, const mjData* d, const RotorAero* rotors,
                                     const PropwashParams& p, const WindField& wind, const double wing_normal_W[3],
                                     double rho) {
  RotorSlipstreams out;
  if (!rotors || !p.enabled) return out;
  if (rotors->rotors().size() > static_cast<std::size_t>(RotorSlipstreams::kMaxRotors))
    throw std::runtime_error("propwash: at most " + std::to_string(RotorSlipstreams::kMaxRotors) + " rotors");
  for (const RotorRef& r : rotors->rotors()) {
    const double* tel = rotors->telemetry(d, out.count);
    double R_WR[9], p_WR[3], v_W[3], w_W[3], wind_W[3], u_W[3];
    rotor_frame_W(d, r, R_WR, p_WR);
    const double n_W[3] = {R_WR[2], R_WR[5], R_WR[8]};
    body_point_velocity_W(m, d, r.parent_body, p_WR, v_W, w_W);
    wind.velocity_W(p_WR, d->time, wind_W);
    mju_sub3(u_W, wind_W, v_W);
    out.tubes[out.count++] =
        make_slipstream_tube(p, p_WR, n_W, rotors->radius(), tel[RotorAeroTelemetry::kInflowV0], u_W, wing_normal_W,
                             r.spin_sign, tel[RotorAeroTelemetry::kShaftTorque], rho);
  }
  return out;
}

}  // namespace hongsim
