#pragma once
// What every fuzz target shares: the input written to a private file (hongsim's readers take
// paths, as the CLI does), and the one rule they all check: bad input is a std::exception
// with a message, the project's one-line error; anything else (a crash, a sanitizer report,
// a hang, unbounded memory) is a finding libFuzzer reports.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace hongsim::fuzz {

// A directory of this process's own under /dev/shm (or the temp dir), made once.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
    const std::filesystem::path d = base / ("hongsim_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_input(const std::string& name, std::string_view data) {
  const std::filesystem::path p = scratch_dir() / name;
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) std::abort();
  if (!data.empty() && std::fwrite(data.data(), 1, data.size(), f) != data.size()) std::abort();
  std::fclose(f);
  return p;
}

// An error message must be one non-empty line (the CLI prints it as "hongsim: <message>").
inline void check_message(const char* what) {
  const std::string_view m(what);
  if (m.empty() || m.find('\n') != std::string_view::npos) std::abort();
}

// Splits the input at the first "\n---8<---\n" into two files' contents (targets whose
// reader follows references to a second file: a scenario's base:, for instance).
inline std::pair<std::string_view, std::string_view> split_two(std::string_view data) {
  constexpr std::string_view kCut = "\n---8<---\n";
  const auto at = data.find(kCut);
  if (at == std::string_view::npos) return {data, {}};
  return {data.substr(0, at), data.substr(at + kCut.size())};
}

}  // namespace hongsim::fuzz
