#pragma once
// Which points of a scalar entry's range the gap workflow flies, and when. The scan is
// `intervals` + 1 evenly spaced points, ends included, less those at the baseline. It is flown
// in passes:
// - the end of the range on each side of the baseline, for every entry: an entry that moves the
//   model by nothing measurable even there is not scanned further (a ground effect at 1 m);
// - on each side the point nearest the baseline (the local slope, where nothing improves);
// - the coarse scan, every second point outwards from there, on a side where the nearest point
//   or the end improves on the nominal model: on a cost convex along the side, the nearest point
//   fails to improve only where the minimum lies within half its distance, and the end fails
//   too only where it lies outside (the 20 s budget case: 128 -> 119 replays, same fit);
// - the rest, for the few entries whose scan so far explains the residual best. A fine scan only
//   pays where a fit will start from it (its vertex, gap/scan_vertex.h); of the 24-entry hover
//   library's 108 scan points, most show a cost far above the nominal model's, where a finer
//   look changes nothing.
#include <cstddef>
#include <vector>

namespace hongsim::gap {

constexpr int kScanIntervals = 5;       // a scalar entry's scan: 6 points, ends included
constexpr std::size_t kFineScans = 4;   // entries whose scan is flown at all its points

struct ScanPlan {
  std::vector<double> ends;     // flown for every scanned entry
  std::vector<double> nearest;  // ... for those that move the model at their ends
  std::vector<double> coarse;   // ... on the sides where one of those improves
  std::vector<double> fine;     // ... for the best ones; the passes are the whole scan
};

// Points closer to `baseline` than 5 % of the range are left out (the nominal model is one).
ScanPlan scan_plan(double lo, double hi, double baseline, int intervals);

}  // namespace hongsim::gap
