// Model overlay YAML (sim/model_overlay.h), applied to the bundled aircraft.
#include <exception>

#include "fuzz_input.h"
#include "sim/model.h"
#include "sim/model_overlay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim;
  static const ModelPtr bundled = load_model(bundled_model("hong_he.xml"));
  const auto file = fuzz::write_input("overlay.yaml", {reinterpret_cast<const char*>(data), size});
  ModelPtr m(mj_copyModel(nullptr, bundled.get()));
  try {
    apply_overlay_file(m.get(), file);
  } catch (const std::exception& e) {
    fuzz::check_message(e.what());
  }
  return 0;
}
