#pragma once
// The quasi_steady rotor's model, generated from the same MJCF as the blade-resolved one
// (never a second hand-written copy): the includes inlined, every rotor{i}_blade{k} body
// removed with whatever refers to it (hinge sensors, keyframe entries), each hub given the
// hub's and its blades' mass and inertia as one rigid body (at zero hinge angles, from the
// compiled model), the quasi_steady_rotor calibration written into <custom>, and the larger
// timestep. The result is plain MJCF that MuJoCo's own tools load.
//
// Why a larger step is safe: the step of the blade-resolved model (1e-4 s) is set by the
// blades' lead-lag dynamics and the hinge stops (solref 2e-4 s), which this model does not
// have. What remains is the hub's spin (driven by the motor's electrics, which advance by
// their exact exponential), the airframe, the elevon servos (omega dt ~ 0.5 at 1 ms, with
// implicit damping), the gear contacts (solref 0.02 s = 20 steps) and the flight software's
// 1 kHz clock, which needs the step to divide 1 ms. The stand check at two steps
// (stand/quasi_steady_calibration.h) measures what is left.
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "physics/quasi_steady_rotor.h"
#include "sim/mjcf_document.h"
#include "sim/model.h"

namespace hongsim {

constexpr double kQuasiSteadyTimestep_s = 1e-3;

// Further edits of the document before the rotor's are made (a variant's, sim/model_variant.h).
using MjcfEdit = std::function<void(mjcf::Document&)>;

// The generated MJCF text. Throws std::runtime_error naming the file on a model without
// rotors, without blades, or with asset files (not supported: they would need their paths).
std::string quasi_steady_mjcf(const std::filesystem::path& mjcf, const QuasiSteadyRotorParams& params,
                              double timestep_s = kQuasiSteadyTimestep_s, const MjcfEdit& edit = {});

// The same, compiled and validated (sim/model.h's load_model).
ModelPtr load_quasi_steady_model(const std::filesystem::path& mjcf, const QuasiSteadyRotorParams& params,
                                 double timestep_s = kQuasiSteadyTimestep_s, const MjcfEdit& edit = {});

// The calibration in a stand.json ("quasi_steady": {"params": {name: [values]}}, written by
// `hongsim stand`, stand/quasi_steady_calibration.h). Throws naming `where` if it has none.
QuasiSteadyRotorParams quasi_steady_params_from_stand(const nlohmann::json& stand, const std::string& where);
nlohmann::json quasi_steady_params_json(const QuasiSteadyRotorParams& params);

// The bundled rotor's stand result (mjcf/stand.json: `hongsim stand` on the bundled stand).
std::filesystem::path bundled_stand_result();

}  // namespace hongsim
