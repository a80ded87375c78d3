#pragma once
// The residual channels of a stand comparison (measured stand log vs the model's, both in
// gap/stand_log.h's format) on a common time grid. The load cell's record is dominated by
// once-per-revolution content (a blade imbalance's rotating force, the hinges' lead-lag), whose
// phase is not reproducible between runs, so every channel is a mean over two whole revolutions
// around the grid time (cut at blade 1's passes through angle 0 in the logged encoder angle),
// plus:
//   moment_along_command, moment_across_command   N m: the in-plane moment resolved along the
//       direction the command asks for and 90 deg ahead of it. phi is where the disc is to carry
//       more thrust (StandMeasurement::thrust_azimuth_deg), so the commanded moment points at
//       phi - 90 deg; a moment turned by delta gives |M| (cos delta, sin delta). A rotated moment
//       (encoder offset or delay, an ESC lag) moves the across component; an attenuated one (ESC
//       lag, hinge friction, thrust loss) the along component. Unlike a direction angle they stay
//       defined at A = 0.
//   vib_force_inplane                     N: RMS of the in-plane force about its window mean,
//       the level of the 1/rev imbalance, which a mean removes.
// C, A and phi are the experiment's inputs, not channels (they are the regressors).
#include <Eigen/Core>

#include <vector>

#include "gap/channels.h"
#include "io/flight_log.h"

namespace hongsim::gap {

const std::vector<ChannelInfo>& stand_channels();
int stand_channel_index(const std::string& name);  // throws if unknown

// Grid times at `rate_hz` (e.g. 50 Hz), from one window after the log's start to one before its
// end, so that every window lies inside the log.
std::vector<double> stand_grid(const io::FlightLog& log, double rate_hz);

// y(r, c): channel c at grid time r.
Eigen::MatrixXd stand_channel_matrix(const io::FlightLog& log, const std::vector<double>& grid);

// The regimes a stand residual can be localised in, on the grid: C, A, phi, rotor speed, the
// rates of change of C and A (a step's transient), and time.
std::vector<Regressor> stand_regressors(const io::FlightLog& log, const std::vector<double>& grid);

}  // namespace hongsim::gap
