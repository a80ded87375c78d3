#pragma once
// The message of the exception a call throws, or "" if it throws none: for tests that check
// what an error says.
#include <exception>
#include <string>

namespace hongsim::testing_support {

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace hongsim::testing_support
