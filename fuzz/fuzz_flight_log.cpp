// A measured flight log (gap/measured_log.h: the gap workflow's input, DESIGN §7 columns).
#include <exception>

#include "fuzz_input.h"
#include "gap/measured_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim;
  const auto file = fuzz::write_input("log.csv", {reinterpret_cast<const char*>(data), size});
  try {
    read_measured_log(file, 0.05);
  } catch (const std::exception& e) {
    fuzz::check_message(e.what());
  }
  return 0;
}
