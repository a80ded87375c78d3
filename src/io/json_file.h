// JSON files (sidecars, reports): thin helpers over nlohmann::json that name the file in
// every error and never leave a half-written file behind.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace hongsim::io {

// Parses the file; throws std::runtime_error "<path>: ..." if it cannot be opened or parsed.
nlohmann::json read_json(const std::filesystem::path& path);

// Writes atomically, indented by 2, with a trailing newline. Doubles are written as the
// shortest text that reads back bit-exact; NaN and infinities are written as null (JSON
// has no spelling for them).
void write_json(const std::filesystem::path& path, const nlohmann::json& value);

}  // namespace hongsim::io
