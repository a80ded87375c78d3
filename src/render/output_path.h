#pragma once
// Up-front check that an output file can be written, before any simulation time is spent.
#include <filesystem>
#include <string>

namespace hongsim::render {

// Creates the parent directories if needed and creates (and removes) a probe file next to
// `out` (access(2) would say yes to root for any directory). Throws std::runtime_error
// "<what>: <reason>" in one line if `out` is empty, a directory, or cannot be created.
void check_output_path(const std::filesystem::path& out, const std::string& what);

}  // namespace hongsim::render
