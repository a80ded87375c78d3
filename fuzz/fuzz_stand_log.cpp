// A measured stand log (gap/stand_log.h: the load cell, encoder and battery at the cell's rate).
#include <exception>

#include "fuzz_input.h"
#include "gap/stand_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim;
  const auto file = fuzz::write_input("stand.csv", {reinterpret_cast<const char*>(data), size});
  try {
    read_stand_log(file, 0.01);
  } catch (const std::exception& e) {
    fuzz::check_message(e.what());
  }
  return 0;
}
