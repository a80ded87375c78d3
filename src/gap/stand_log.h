#pragma once
// Stand logs (issue 12 §2 `--stand`): what a real swashplateless test stand records while it
// flies a protocol (gap/stand_protocol.h) - the commands, the encoder, the ESC side and the
// 6-axis load cell, one row per load-cell sample - never internal states (no hinge angles,
// inflow or per-blade loads). Columns, SI units:
//   t              s, from the protocol's start (after the spin-up)
//   C, A           throttle units: the law's nominal throttle and cyclic amplitude
//   phi            rad: the commanded moment direction (as the protocol gives it, within +-2 pi)
//   rotor_angle    rad in [0, 2 pi): blade 1's angle about the thrust axis (measured: the 12-bit
//                  AS5600 count, as gap/measurement.h quantises the flight's encoders)
//   rotor_speed    rad/s, positive in the spin direction (measured: the stand firmware's estimate
//                  from the AS5600 readings, fsw/rotor_angle_estimator.h, which carries the
//                  encoder's quantisation and a ~5 ms low-pass; a seed does not change it)
//   force_{x,y,z}  N:   the wrench the rotor assembly exerts on the stand, tared at rest, in the
//   torque_{x,y,z} N m: load cell's axes (= world: thrust along +z), the moment about the load
//                  cell's site (the hub is 35 mm above it on test_stand.xml). Each sample is the
//                  mean over its sample period, as an integrating ADC delivers it (no aliasing
//                  of the 2/rev and blade-passing content into the 1 kHz record).
//   battery_v, battery_a   V, A: the stand's supply, the pack model of mjcf/powertrain.xml
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gap/stand_protocol.h"
#include "io/flight_log.h"
#include "sim/model_overlay.h"

namespace hongsim::gap {

const std::vector<std::string>& stand_log_columns();

struct StandNoise {
  // ATI Mini40 SI-40-2 (the class of 6-axis cell a 28 N rotor needs: Fz 120 N, Txyz 2 N m)
  // resolution with its 16-bit DAQ: Fx,Fy 1/100 N, Fz 1/50 N, Txyz 1/4000 N m. Taken as one
  // sigma per 1 kHz sample, the coarser Fz figure for all three forces (estimate: a rotor's
  // vibration on the mount adds to the cell's own noise).
  double force_sigma_n = 0.02;
  double torque_sigma_n_m = 2.5e-4;
  int encoder_bits = 12;           // AS5600
  // The firmware's speed estimate: angle differences at the encoder's 910 Hz with a 12-bit LSB
  // (1.53 mrad, uniform quantisation error LSB/sqrt(12) per reading, two readings per
  // difference): 1.53e-3 * sqrt(2/12) * 910 = 0.57 rad/s per sample; 0.6 taken. The rig's own
  // estimator sees a noise-free angle, so this jitter is added to the logged speed.
  double speed_sigma_rad_s = 0.6;
  double battery_v_sigma = 0.01;   // power module ADC, as the flight's (gap/measurement.h)
  double battery_a_sigma = 0.05;   // A
};

// Flies the protocol on the stand (the protocol's model, its overlays, its inline effects with
// `extra` merged over them) and returns the log at the load-cell rate. noise == nullptr: the
// ideal record (true rotor angle, the firmware's noise-free speed estimate, noise-free wrench
// and battery); else measured with that noise, drawn from `seed`.
// With `in_phase_with` (a record of the same protocol), the model's rotor is turned to the
// record's logged angle at the start and at every command change (StandRig::shift_rotor_angle):
// the lead-lag transient a change sets off depends on the rotor's angle at that instant, and a
// model whose speed differs by 0.1 % drifts by radians from the record over a protocol. The
// record's angle is the encoder's floor-quantised count; half an LSB (`record_angle_lsb_rad`)
// is added back. Else every run of a protocol starts at the same angle, right after the
// spin-up. Throws if the load-cell rate does not divide the physics rate.
struct InPhase {
  const io::FlightLog* record = nullptr;
  double record_angle_lsb_rad = 0;
};
io::FlightLog run_stand_protocol(const StandProtocol& protocol, const EffectOverlay& extra, std::uint64_t seed,
                                 const StandNoise* noise, InPhase in_phase = {});

// Writes a log with stand_log_columns() (atomically: a complete file or none).
void write_stand_log(const std::filesystem::path& path, const io::FlightLog& log);

// Reads and validates a measured stand log with a flight-test engineer's checks: every column
// of stand_log_columns() present (extra columns are fine), time strictly increasing, no NaN or
// infinity, phi and rotor_angle in radians (a column of degrees is caught by its range), and a
// log that covers the protocol. Each failure is one line naming the file, the column and the
// row (1-based data row).
io::FlightLog read_stand_log(const std::filesystem::path& path, double protocol_duration_s);

}  // namespace hongsim::gap
