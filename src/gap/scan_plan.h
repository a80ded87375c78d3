#pragma once
// Which points of a scalar entry's range the gap workflow flies, and when. The scan is
// `intervals` + 1 evenly spaced points, ends included, less those at the baseline. It is flown
// in two passes: a coarse one for every entry (on each side of the baseline the nearest point,
// every second one outwards from it, and the end), then the rest for the few entries whose
// coarse scan explains the residual best. A fine scan only pays where a fit will start from it
// (its vertex, gap/scan_vertex.h); of the 24-entry hover library's 108 scan points, most show a
// cost far above the nominal model's, where a finer look changes nothing.
#include <vector>

namespace hongsim::gap {

struct ScanPlan {
  std::vector<double> coarse;  // flown for every scanned entry
  std::vector<double> fine;    // flown for the best ones; coarse + fine is the whole scan
};

// Points closer to `baseline` than 5 % of the range are left out (the nominal model is one).
ScanPlan scan_plan(double lo, double hi, double baseline, int intervals);

}  // namespace hongsim::gap
