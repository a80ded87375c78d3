// Test fixture (tests/fsw_mixer_test.cpp): a plugin built against a different ABI version.
// Lives in the plugin directory's testing/ subfolder, so it is never listed as available.
#include "fsw/plugin_abi.h"

namespace {
const char* const kKeys[] = {"x"};
void* create(const hsConfig*) { return nullptr; }
void destroy(void*) {}
void reset(void*) {}
void step(void*, const hsMixerInput*, hsMixerOutput*) {}
const hsPlugin kPlugin = {HS_PLUGIN_ABI_VERSION + 998, "bad_abi", kKeys, 1, create, destroy, reset, step};
}  // namespace

extern "C" HS_PLUGIN_EXPORT const hsPlugin* hongsim_plugin(void) { return &kPlugin; }
