// Atomic file replacement: readers of an output path see either the old file or the
// complete new one, never a half-written file, even if the writer dies midway.
#pragma once

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string_view>

namespace hongsim::io {

// Temporary sibling used while writing `target`: "<target>.tmp.<pid>". It lives in the
// same directory because rename(2) is only atomic within one filesystem.
std::filesystem::path temp_path_for(const std::filesystem::path& target);

// fsyncs `temp` and renames it over `target`; removes `temp` if that fails.
void commit_temp_file(const std::filesystem::path& temp, const std::filesystem::path& target);

// An output directory a command is about to fill: created if missing, and proven writable by
// creating and removing a probe file, so that a bad --out (a path under a file, a read-only or
// full filesystem) is one clear error before any simulation runs. Throws std::runtime_error
// naming the directory and the reason.
void require_writable_directory(const std::filesystem::path& dir);

// Writes `contents` to `path` atomically, creating parent directories. Throws
// std::runtime_error naming the path if it cannot be written; an existing file at `path`
// is then left untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// For outputs produced as a stream: write through stream(), then commit(). Destroying the
// object without commit() (e.g. an exception unwinding) discards the temporary file and
// leaves any existing file at the path untouched.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path path);  // creates parent directories
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::filesystem::path& path() const { return path_; }

  // Flushes, fsyncs and renames into place; throws if any write failed. Call once.
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace hongsim::io
