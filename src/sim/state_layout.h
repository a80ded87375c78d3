#pragma once
// Every piece of persistent effect state lives in mjData::userdata (MuJoCo's model/data
// split: mj_copyData, mj_resetData and finite differences then see the whole state).
// Effects reserve named slot ranges once at construction; the model must declare
// <size nuserdata=...> large enough.
#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace hongsim {

class StateLayout {
 public:
  struct Slot { std::string owner; int offset, size; };

  // Returns the offset of `size` new doubles owned by `owner`.
  int reserve(const std::string& owner, int size) {
    slots_.push_back({owner, size_, size});
    size_ += size;
    return slots_.back().offset;
  }
  int size() const { return size_; }
  const std::vector<Slot>& slots() const { return slots_; }

  void check_fits(const mjModel* m) const {
    if (m->nuserdata < size_)
      throw std::runtime_error("model declares <size nuserdata=\"" +
                               std::to_string(m->nuserdata) + "\"> but hongsim needs " +
                               std::to_string(size_));
  }

 private:
  std::vector<Slot> slots_;
  int size_ = 0;
};

}  // namespace hongsim
