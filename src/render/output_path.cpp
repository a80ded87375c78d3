#include "render/output_path.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "io/atomic_file.h"

namespace hongsim::render {
namespace fs = std::filesystem;

void check_output_path(const fs::path& out, const std::string& what) {
  if (out.empty() || out.filename().empty() || out.filename() == "." || out.filename() == "..")
    throw std::runtime_error(what + ": '" + out.string() + "' is not a file path");
  std::error_code ec;
  if (fs::is_directory(out, ec))
    throw std::runtime_error(what + ": " + out.string() + " is a directory, expected a file path");
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(what + ": cannot create directory " + dir.string() + ": " + ec.message());
  fs::path probe = io::temp_path_for(out);
  probe += ".probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(what + ": cannot write to " + dir.string() + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace hongsim::render
