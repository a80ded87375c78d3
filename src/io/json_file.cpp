#include "io/json_file.h"

#include <stdexcept>
#include <string>

#include "io/atomic_file.h"
#include "io/read_file.h"

namespace hongsim::io {

nlohmann::json read_json(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": invalid JSON: " + e.what());
  }
}

void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  // nlohmann's serializer already prints doubles shortest-round-trip and non-finite as
  // null (tested); the only thing it can throw on is invalid UTF-8 in a string.
  std::string text;
  try {
    text = value.dump(2);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": cannot serialise JSON: " + e.what());
  }
  text += '\n';
  write_file_atomically(path, text);
}

}  // namespace hongsim::io
