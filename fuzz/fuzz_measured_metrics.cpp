// libFuzzer target: the measured-metrics reader (fuzz/readers.h).
#include "readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim::fuzz;
  const std::optional<std::string> message = feed(Reader::measured_metrics, {reinterpret_cast<const char*>(data), size});
  if (message && !message_ok(*message)) std::abort();
  return 0;
}
