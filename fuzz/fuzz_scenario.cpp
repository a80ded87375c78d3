// Scenario YAML with base: inheritance (sim/scenario.h). The input is a scenario and, after
// the cut line, a second file "base.yaml" it may derive from (or that derives from it: a cycle).
#include <exception>

#include "fuzz_input.h"
#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim;
  const auto [main, base] = fuzz::split_two({reinterpret_cast<const char*>(data), size});
  fuzz::write_input("base.yaml", base);
  const auto file = fuzz::write_input("scenario.yaml", main);
  try {
    load_scenario(file);
  } catch (const std::exception& e) {
    fuzz::check_message(e.what());
  }
  return 0;
}
