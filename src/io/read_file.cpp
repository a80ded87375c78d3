#include "io/read_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace hongsim::io {

std::string read_file(const std::filesystem::path& path) {
  // Sized up front and read in one go: logs reach tens of MB, and growing a buffer while
  // reading costs more than parsing it.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);  // fails on directories
  if (ec) throw std::runtime_error(path.string() + ": cannot open: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.gcount() != static_cast<std::streamsize>(text.size())) {
    throw std::runtime_error(path.string() + ": read failed (file changed while reading?)");
  }
  return text;
}

}  // namespace hongsim::io
