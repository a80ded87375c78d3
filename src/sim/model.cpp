#include "sim/model.h"

#include <stdexcept>

#include "io/one_line.h"
#include "sim/mujoco_errors.h"
#include "sim/params.h"

namespace hongsim {
namespace {

// MuJoCo's parser messages span several lines; hongsim's errors are one line (issue 2).
std::string one_line(const char* text) {
  std::string out;
  bool gap = false;
  for (const char* c = text; *c; ++c) {
    if (*c == '\n' || *c == '\r' || *c == '\t' || *c == ' ') {
      gap = !out.empty();
      continue;
    }
    if (gap) out += ' ';
    gap = false;
    out += *c;
  }
  return out;
}

}  // namespace

ModelPtr load_model(const std::filesystem::path& mjcf) {
  install_mujoco_handlers();
  std::error_code ec;
  if (!std::filesystem::exists(mjcf, ec) || ec)
    throw std::runtime_error(io::quoted(mjcf.string(), 240) + ": no such MJCF file");
  char error[1024] = "";
  ModelPtr m(mj_loadXML(mjcf.string().c_str(), nullptr, error, sizeof(error)));
  // MuJoCo's parser quotes the offending text: keep 300 bytes of its message.
  if (!m) throw std::runtime_error(mjcf.string() + ": MJCF error: " + io::quoted(one_line(error), 300));
  try {
    validate_params(m.get());
  } catch (const std::exception& e) {
    throw std::runtime_error(mjcf.string() + ": " + e.what());
  }
  return m;
}

std::filesystem::path bundled_model(const std::string& file_name) {
  return std::filesystem::path(HONGSIM_SOURCE_DIR) / "mjcf" / file_name;
}

int optional_id(const mjModel* m, mjtObj type, const std::string& name) {
  return mj_name2id(m, type, name.c_str());
}

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = optional_id(m, type, name);
  if (id < 0)
    throw std::runtime_error(std::string("model has no ") + mju_type2Str(type) + " named '" +
                             name + "'");
  return id;
}

}  // namespace hongsim
