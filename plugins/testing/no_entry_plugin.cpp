// Test fixture (tests/fsw_mixer_test.cpp): a shared library that is not a hongsim plugin
// (no hongsim_plugin entry point).
extern "C" HS_FIXTURE_EXPORT int not_a_plugin(void) { return 42; }
