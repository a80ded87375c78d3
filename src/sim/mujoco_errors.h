#pragma once
// MuJoCo's warnings and errors become C++ exceptions or stop the run with a message.
// MuJoCo 2.2.2 resets mjData silently on an unstable simulation (mj_checkAcc) and only
// counts the event in d->warning; hongsim never lets that pass (DESIGN: any MuJoCo
// warning fails a test, a diverging run stops with a message).
#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

namespace hongsim {

// The simulation cannot go on: the run stops with this message and keeps its log.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Raised when MuJoCo reports a warning (e.g. "Nan, Inf or huge value in QACC").
class MujocoWarning : public SimulationFailure {
 public:
  using SimulationFailure::SimulationFailure;
};

// Raised when an effect writes a non-finite force, torque or control (sim/simulation.h names
// the effect, the body or actuator, and the time) before MuJoCo would see it.
class EffectFault : public SimulationFailure {
 public:
  using SimulationFailure::SimulationFailure;
};

// Installs mju_user_warning / mju_user_error handlers once per process. Warnings are
// recorded (thread-local) and raised by check_mujoco_warnings(); errors print one line
// and exit(2), because MuJoCo's C code cannot be unwound by a C++ exception.
void install_mujoco_handlers();

// Throws MujocoWarning if MuJoCo issued any warning since the last call or if any
// d->warning counter is non-zero. `context` names the run for the message.
void check_mujoco_warnings(const mjData* d, const std::string& context);
// The same, naming `time_s` as the time of the failure: MuJoCo resets mjData (time too)
// before it reports an unstable state, so the caller remembers the step's start time.
void check_mujoco_warnings(const mjData* d, const std::string& context, double time_s);

// Forgets warnings recorded so far (for tests that provoke one on purpose).
void clear_mujoco_warnings(mjData* d);

// The handler install_mujoco_handlers() installs; exposed so the test main can wrap it.
void record_mujoco_warning(const char* message);

}  // namespace hongsim
