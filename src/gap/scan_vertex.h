#pragma once
// Where a scanned scalar entry's fit starts: the vertex of the parabola through the scan's best
// point and its neighbours. The scan has measured the cost; a secant through the nominal model
// only guesses it, and on a rugged cost a short fit from a guess can walk away from the truth
// (a hidden canard incidence of -0.35 deg: scan 1.55 / 1.28 / 1.56x the floor at
// -0.5 / -0.3 / -0.1, secant -0.239, the step fit ended at -0.208 and was refused).
#include <optional>
#include <vector>

namespace hongsim::gap {

struct ScanPoint {
  double value;  // the parameter
  double cost;   // the residual's mean square over its floor there
};

// The cost's vertex near the scan's lowest point: a parabola through that point and its two
// neighbours in value (the two nearest ones where it is an end of the scan), its vertex kept
// inside the span of the three. nullopt where the scan has fewer than three points or the
// three are not convex (a plateau, a kink: the best point itself is then the better start).
std::optional<double> scan_vertex(std::vector<ScanPoint> scan);

}  // namespace hongsim::gap
