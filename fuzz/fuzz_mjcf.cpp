// An MJCF model through MuJoCo's parser and hongsim's <custom> parameter catalogue
// (sim/model.h's load_model), then the rotor finder and the quasi_steady generator, which
// read the model's structure.
#include <exception>

#include "fuzz_input.h"
#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/quasi_steady_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim;
  const auto file = fuzz::write_input("model.xml", {reinterpret_cast<const char*>(data), size});
  try {
    ModelPtr m = load_model(file);
    if (!find_rotors(m.get()).empty()) {
      QuasiSteadyRotorParams p;
      p.speed_rad_s = {500};
      p.cyclic_gain = {1};
      p.cyclic_phase_deg = {0};
      p.cyclic_tau_s = {0.04};
      p.thrust_loss_per_moment2 = p.torque_rise_per_moment2 = {0};
      quasi_steady_mjcf(file, p);
    }
  } catch (const std::exception& e) {
    fuzz::check_message(e.what());
  }
  return 0;
}
