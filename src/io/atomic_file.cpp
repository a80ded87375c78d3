#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hongsim::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int err) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(err));
}

void create_parent_directories(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    throw std::runtime_error(path.string() + ": cannot create directory " + parent.string() +
                             ": " + ec.message());
  }
}

void rename_into_place(const std::filesystem::path& temp, const std::filesystem::path& target) {
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(target, "cannot replace file", err);
  }
}

}  // namespace

void require_writable_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("output directory " + dir.string() + ": cannot create it: " + ec.message());
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("output directory " + dir.string() + ": not a directory");
  // A probe written and synced: a full filesystem fails here, not hours into a campaign.
  const std::filesystem::path probe = dir / (".hongsim_write_probe." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("output directory " + dir.string() + ": cannot write to it: " + std::strerror(errno));
  const char byte = 0;
  const bool ok = ::write(fd, &byte, 1) == 1 && ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  std::filesystem::remove(probe, ec);
  if (!ok) throw std::runtime_error("output directory " + dir.string() + ": cannot write to it: " + std::strerror(err));
}

std::filesystem::path temp_path_for(const std::filesystem::path& target) {
  std::filesystem::path temp = target;
  temp += ".tmp." + std::to_string(::getpid());
  return temp;
}

void commit_temp_file(const std::filesystem::path& temp, const std::filesystem::path& target) {
  // fsync before rename so a crash cannot leave the new name pointing at unwritten data.
  const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    fail(target, "cannot sync " + temp.string(), err);
  }
  ::close(fd);
  rename_into_place(temp, target);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  create_parent_directories(path);
  const std::filesystem::path temp = temp_path_for(path);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, "cannot write", errno);

  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      fail(path, "cannot write", err);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(path, "cannot write", err);
  }
  rename_into_place(temp, path);
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path path)
    : path_(std::move(path)), temp_(temp_path_for(path_)) {
  create_parent_directories(path_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) fail(path_, "cannot write", errno);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  out_.close();
  ::unlink(temp_.c_str());
}

void AtomicOutputFile::commit() {
  if (committed_) throw std::runtime_error(path_.string() + ": committed twice");
  out_.close();  // flushes; a failed write anywhere before leaves failbit set
  if (!out_) {
    ::unlink(temp_.c_str());
    committed_ = true;  // nothing left for the destructor to clean up
    throw std::runtime_error(path_.string() + ": write failed (disk full?)");
  }
  committed_ = true;
  commit_temp_file(temp_, path_);
}

}  // namespace hongsim::io
