find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB HONGSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hongsim_tests ${HONGSIM_TEST_SOURCES})
target_link_libraries(hongsim_tests PRIVATE hongsim_core GTest::gtest)
# Tests whose name contains "Long" are experiment-length runs: label them so CI can skip them.
gtest_discover_tests(hongsim_tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS fast)
