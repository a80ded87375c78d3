#pragma once
// Reading measured flight data for the gap workflow, with the checks a flight-test engineer's
// tools make before trusting a log: every required column (gap/measurement.h) present, time
// strictly increasing, no NaN or infinity, angles in radians (a column of degrees is caught by
// its range), and a log that covers the experiment. Each failure is one line naming the file,
// the column and the row (1-based data row, the header being row 0).
#include <filesystem>

#include "io/flight_log.h"

namespace hongsim::gap {

io::FlightLog read_measured_log(const std::filesystem::path& path, double scenario_duration_s);

}  // namespace hongsim::gap
