// Reading a whole file into memory, with errors that name the file.
#pragma once

#include <filesystem>
#include <string>

namespace hongsim::io {

// The file's bytes. Throws std::runtime_error "<path>: cannot open: <reason>" for a missing,
// unreadable or non-regular file (e.g. a directory).
std::string read_file(const std::filesystem::path& path);

}  // namespace hongsim::io
