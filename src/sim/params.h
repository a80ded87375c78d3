#pragma once
// Physical parameters live in MJCF <custom><numeric name="effect.param"> so one file
// describes one aircraft (DESIGN §3). Every name hongsim knows is in the catalogue with its
// size and valid range; unknown names, wrong sizes and out-of-range values are rejected at
// load time, and an effect whose parameters are present must have all of them.
#include <mujoco/mujoco.h>

#include <string>
#include <string_view>
#include <vector>

namespace hongsim {

struct ParamSpec {
  std::string name;  // "<effect>.<param>"
  int size;          // number of values; 0 = any length >= 1
  double min, max;   // inclusive range for every value
  bool integer;      // values must be whole numbers (counts, switches, model selectors)
  std::string doc;   // unit and meaning
};

// Every parameter hongsim understands.
const std::vector<ParamSpec>& param_catalog();
const ParamSpec* find_param_spec(std::string_view name);

// Throws std::runtime_error naming the parameter on the first problem found.
void validate_params(const mjModel* m);

// Read access to a model's parameters (views into m->numeric_data).
bool has_param(const mjModel* m, std::string_view name);
double param(const mjModel* m, std::string_view name);  // scalar; throws if missing
std::vector<double> param_vector(const mjModel* m, std::string_view name);
// A <custom><text> parameter split at whitespace (geom-name lists); throws if missing.
std::vector<std::string> param_words(const mjModel* m, std::string_view name);
bool effect_enabled(const mjModel* m, std::string_view effect);  // "<effect>.enabled" != 0
// True if the model carries any parameter of `effect`.
bool has_effect_params(const mjModel* m, std::string_view effect);

// Overwrite a parameter in the compiled model (overlays, studies). Validates like loading.
void set_param(mjModel* m, std::string_view name, const std::vector<double>& values);

}  // namespace hongsim
