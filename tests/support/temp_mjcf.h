#pragma once
// A scratch copy of the bundled mjcf/ directory for tests that need modified or malformed
// models: MJCF <include> paths are relative to the including file, so variants of
// rotor.xml etc. are made by copying all pieces and editing the copies.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/model.h"

namespace hongsim::test {

class TempMjcfDir {
 public:
  explicit TempMjcfDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("hongsim_test_" + std::to_string(::getpid()) + "_" + tag + "_" +
            std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    for (const auto& entry : std::filesystem::directory_iterator(bundled_model("rotor.xml").parent_path()))
      if (entry.path().extension() == ".xml")
        std::filesystem::copy_file(entry.path(), dir_ / entry.path().filename());
  }
  ~TempMjcfDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempMjcfDir(const TempMjcfDir&) = delete;
  TempMjcfDir& operator=(const TempMjcfDir&) = delete;

  std::filesystem::path path(const std::string& file) const { return dir_ / file; }

  std::string read(const std::string& file) const {
    std::ifstream in(path(file), std::ios::binary);
    if (!in) throw std::runtime_error("TempMjcfDir: cannot read " + path(file).string());
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
  }

  std::filesystem::path write(const std::string& file, const std::string& text) const {
    std::ofstream(path(file), std::ios::binary) << text;
    return path(file);
  }

  // Replaces the one occurrence of `from` in `file`; throws if it is absent or repeated, so
  // an edit that no longer matches the bundled model fails the test instead of silently
  // testing the unmodified model.
  std::filesystem::path replace(const std::string& file, const std::string& from,
                                const std::string& to) const {
    std::string text = read(file);
    const auto pos = text.find(from);
    if (pos == std::string::npos || text.find(from, pos + 1) != std::string::npos)
      throw std::logic_error("TempMjcfDir: '" + from + "' must occur exactly once in " + file);
    text.replace(pos, from.size(), to);
    return write(file, text);
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace hongsim::test
