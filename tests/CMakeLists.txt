find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB HONGSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hongsim_tests ${HONGSIM_TEST_SOURCES})
target_link_libraries(hongsim_tests PRIVATE hongsim_core GTest::gtest)
target_include_directories(hongsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/fuzz)
# Two labels: "fast" runs in CI on every submission; tests whose name contains "Long"
# (experiment-length runs, the full paper suite) carry the label "long".
gtest_discover_tests(hongsim_tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  TEST_FILTER "-*Long*"
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS fast)
gtest_discover_tests(hongsim_tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  TEST_FILTER "*Long*"
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS long)
# The sweep's tests run jobs through the CLI itself.
add_dependencies(hongsim_tests hongsim)
target_compile_definitions(hongsim_tests PRIVATE HONGSIM_EXECUTABLE="$<TARGET_FILE:hongsim>")
# Under the sanitizers AddressSanitizer owns malloc: the counting allocator is left out.
if(HONGSIM_SANITIZE)
  target_compile_definitions(hongsim_tests PRIVATE HONGSIM_NO_ALLOC_COUNTER)
endif()
