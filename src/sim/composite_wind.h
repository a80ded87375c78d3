#pragma once
// The sum of several wind fields (e.g. lab fans + a gust schedule + turbulence): what a
// scenario hands to Simulation::set_wind. Components are shared, immutable fields.
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/environment.h"

namespace hongsim {

class CompositeWind final : public WindField {
 public:
  CompositeWind() = default;
  explicit CompositeWind(std::vector<std::shared_ptr<const WindField>> fields) {
    for (auto& f : fields) add(std::move(f));
  }
  void add(std::shared_ptr<const WindField> field) {
    if (!field) throw std::runtime_error("CompositeWind: null wind field");
    fields_.push_back(std::move(field));
  }
  std::size_t size() const { return fields_.size(); }
  void velocity_W(const double p_W[3], double t, double v_W[3]) const override {
    v_W[0] = v_W[1] = v_W[2] = 0.0;
    for (const auto& f : fields_) {
      double v[3];
      f->velocity_W(p_W, t, v);
      v_W[0] += v[0];
      v_W[1] += v[1];
      v_W[2] += v[2];
    }
  }

 private:
  std::vector<std::shared_ptr<const WindField>> fields_;
};

}  // namespace hongsim
