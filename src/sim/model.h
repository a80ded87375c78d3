#pragma once
// Owning handles for mjModel/mjData and the one place MJCF is loaded and validated.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>

namespace hongsim {

struct ModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct DataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file and validates its <custom> parameters against the catalogue.
// Throws std::runtime_error "PATH: ..." on malformed MJCF or bad parameters.
ModelPtr load_model(const std::filesystem::path& mjcf);

// Path of a bundled model, e.g. bundled_model("test_stand.xml").
std::filesystem::path bundled_model(const std::string& file_name);

// Name lookups that throw with the model's name and the missing object's name.
int require_id(const mjModel* m, mjtObj type, const std::string& name);
int optional_id(const mjModel* m, mjtObj type, const std::string& name);  // -1 if absent

}  // namespace hongsim
