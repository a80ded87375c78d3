# Flight-software plugins (DESIGN §3 "Plugin"): shared libraries behind src/fsw/plugin_abi.h,
# loaded by name by src/fsw/plugin_loader.h (`mixer: sea` -> libhongsim_mixer_sea.so).
# They need only the ABI header, the header-only math in common/ and Eigen; they do not
# link hongsim_core. Only the entry point hongsim_plugin() is exported.
set(HONGSIM_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(HONGSIM_PLUGIN_DIR ${HONGSIM_PLUGIN_DIR} PARENT_SCOPE)

function(hongsim_add_plugin target output_dir)
  add_library(${target} SHARED ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE Eigen3::Eigen)
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${output_dir}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Clang's sanitizers leave their runtime to the executable (HONGSIM_FUZZ): no check there.
  if(NOT HONGSIM_FUZZ)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()

hongsim_add_plugin(hongsim_mixer_sea ${HONGSIM_PLUGIN_DIR} sea/sea_mixer.cpp)
hongsim_add_plugin(hongsim_mixer_cea ${HONGSIM_PLUGIN_DIR} cea/cea_mixer.cpp)

# Fixtures for the loader tests, in a subfolder that the name search does not list.
hongsim_add_plugin(hongsim_mixer_bad_abi ${HONGSIM_PLUGIN_DIR}/testing testing/bad_abi_plugin.cpp)
hongsim_add_plugin(hongsim_mixer_no_entry ${HONGSIM_PLUGIN_DIR}/testing testing/no_entry_plugin.cpp)
target_compile_definitions(hongsim_mixer_no_entry PRIVATE
  "HS_FIXTURE_EXPORT=__attribute__((visibility(\"default\")))")

# Everything that links hongsim_core (the CLI, the tests) can load these at run time.
add_custom_target(hongsim_plugins DEPENDS
  hongsim_mixer_sea hongsim_mixer_cea hongsim_mixer_bad_abi hongsim_mixer_no_entry)
