#pragma once
// One flight of a scenario, ready to step: the model with the scenario's overlays, the
// vehicle at its start (floor, pedestal, or held in the air), the fans, the flight software
// and the pre-roll before flight time 0 (t0). In the air: 1.5 s spin-up on the weld, then
// 3 s of free hover, as the paper's flights start from a settled hover (the integrators
// learn the trim the weld was holding). On the ground: 0.3 s settling on the gear, then the
// ESCs spool the motors to idle over 0.7 s, as PX4 does after arming (slamming the light
// hubs from rest to flight throttle would drive the blades into their stops).
// Shared by `hongsim run` (which logs it) and `hongsim bench` (which times it).
#include <cstdint>
#include <memory>

#include "fsw/flight_software.h"
#include "sim/fan_wind.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace hongsim {

// The pieces of a flight that do not depend on the flight software, for hosts that drive the
// model otherwise (gap/equation_error.h): the model with the scenario's overlays and inline
// effects; the mixer plugin's configuration (model <custom>, stand result, scenario); the
// scenario's fans with flight time 0 at simulation time t0.
ModelPtr scenario_model(const Scenario& s);
PluginConfig scenario_mixer_config(const mjModel* m, const Scenario& s);
FanWind scenario_fans(const Scenario& s, double t0);

class FlightRig {
 public:
  // Throws std::runtime_error (naming the scenario file) on bad input.
  FlightRig(const Scenario& s, std::uint64_t seed);

  Simulation& sim() { return sim_; }
  const Simulation& sim() const { return sim_; }
  const FlightSoftware& fsw() const { return *fsw_; }
  const FanWind& fans() const { return fans_; }
  const PluginConfig& mixer_config() const { return mixer_config_; }  // as passed to the plugin
  int airframe_body() const { return airframe_; }
  double t0() const { return t0_; }  // simulation time of flight time 0
  double flight_time() const { return sim_.data()->time - t0_; }

  // One physics step: release from the weld when due, flight software (or the ground
  // spool-up before t0), effects, mj_step2. Throws MujocoWarning on divergence.
  void step();

 private:
  Simulation sim_;
  FanWind fans_;
  PluginConfig mixer_config_;
  std::unique_ptr<FlightSoftware> fsw_;
  int airframe_ = -1, hold_weld_ = -1;
  bool held_ = false;
  double t0_ = 0, release_t_ = 0, idle_ = 0;
  static constexpr double kSettle_s = 0.3, kSpool_s = 0.7, kHeld_s = 1.5, kFreeHover_s = 3.0;
};

}  // namespace hongsim
