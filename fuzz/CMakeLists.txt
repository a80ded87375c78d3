# One libFuzzer binary per reader of outside input (issue 16 §1); scripts/fuzz.sh runs them.
foreach(target scenario overlay flight_log stand_log sweep_spec mjcf measured_metrics)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE hongsim_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
