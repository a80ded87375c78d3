cmake_minimum_required(VERSION 3.20)
project(hongsim VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# -DHONGSIM_SANITIZE=ON: the whole project (library, plugins, CLI, tests) under AddressSanitizer
# and UndefinedBehaviorSanitizer, any report fatal.
# -DHONGSIM_FUZZ=ON (clang only; implies HONGSIM_SANITIZE): the same, every object also
# instrumented for libFuzzer's coverage, plus the fuzz targets of fuzz/. One such tree serves
# both the fuzz targets (scripts/fuzz.sh) and the fast suite under the sanitizers
# (scripts/sanitize.sh): the library is compiled once for both.
option(HONGSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HONGSIM_FUZZ "Build the libFuzzer targets (clang; implies HONGSIM_SANITIZE)" OFF)
if(HONGSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HONGSIM_FUZZ needs clang (CXX=clang++ CC=clang)")
  endif()
  set(HONGSIM_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(HONGSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# MuJoCo 2.2.2 is the only version Debian 12 ships; the project relies on its API and
# its lack of engine plugins (DESIGN §3), so the version is pinned.
find_package(mujoco 2.2.2 EXACT REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(Ceres REQUIRED)  # gap workflow: simulator-in-the-loop fits (libceres-dev)
find_package(tinyxml2 REQUIRED)  # the quasi_steady rotor's MJCF, generated (libtinyxml2-dev)

# Flight-software plugins (shared libraries loaded by name); sets HONGSIM_PLUGIN_DIR.
add_subdirectory(plugins)

# The library: one folder per architectural layer (sim, physics, sensors, fsw, stand, bench, io, gap, sweep).
file(GLOB_RECURSE HONGSIM_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/sim/*.cpp ${CMAKE_SOURCE_DIR}/src/physics/*.cpp
  ${CMAKE_SOURCE_DIR}/src/sensors/*.cpp ${CMAKE_SOURCE_DIR}/src/fsw/*.cpp
  ${CMAKE_SOURCE_DIR}/src/stand/*.cpp ${CMAKE_SOURCE_DIR}/src/bench/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp ${CMAKE_SOURCE_DIR}/src/render/*.cpp
  ${CMAKE_SOURCE_DIR}/src/experiments/*.cpp ${CMAKE_SOURCE_DIR}/src/gap/*.cpp
  ${CMAKE_SOURCE_DIR}/src/sweep/*.cpp)
add_library(hongsim_core STATIC ${HONGSIM_LIB_SOURCES})
target_include_directories(hongsim_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(hongsim_core PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads Ceres::ceres tinyxml2::tinyxml2 ${CMAKE_DL_LIBS})
target_compile_definitions(hongsim_core PUBLIC
  HONGSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HONGSIM_VERSION="${PROJECT_VERSION}")
target_compile_definitions(hongsim_core PRIVATE HONGSIM_PLUGIN_DIR="${HONGSIM_PLUGIN_DIR}")
add_dependencies(hongsim_core hongsim_plugins)  # whatever links the core can load them
# Off-screen rendering (src/render): OSMesa (libosmesa6-dev) for a GL context without a
# display; without it the library still builds and rendering fails with a one-line message.
# PNG stills through libpng (libpng-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
target_link_libraries(hongsim_core PUBLIC PNG::PNG)
if(OSMESA_FOUND)
  target_link_libraries(hongsim_core PUBLIC PkgConfig::OSMESA)
  target_compile_definitions(hongsim_core PRIVATE HONGSIM_HAVE_OSMESA=1)
else()
  message(WARNING "OSMesa not found (libosmesa6-dev): hongsim will not be able to render videos")
  target_compile_definitions(hongsim_core PRIVATE HONGSIM_HAVE_OSMESA=0)
endif()

file(GLOB HONGSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(hongsim ${HONGSIM_CLI_SOURCES})
target_link_libraries(hongsim PRIVATE hongsim_core CLI11::CLI11)

if(HONGSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
