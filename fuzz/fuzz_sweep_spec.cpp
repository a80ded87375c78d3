// A sweep spec (sweep/sweep_spec.h) and the jobs it expands to. Its base scenario is the
// second part of the input ("base.yaml").
#include <exception>

#include "fuzz_input.h"
#include "sweep/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hongsim;
  const auto [spec, base] = fuzz::split_two({reinterpret_cast<const char*>(data), size});
  fuzz::write_input("base.yaml", base);
  const auto file = fuzz::write_input("sweep.yaml", spec);
  try {
    const sweep::SweepSpec s = sweep::load_sweep_spec(file);
    const auto jobs = sweep::expand_jobs(s);
    for (const auto& j : jobs) sweep::job_arguments(s, j, fuzz::scratch_dir() / "out");
  } catch (const std::exception& e) {
    fuzz::check_message(e.what());
  }
  return 0;
}
