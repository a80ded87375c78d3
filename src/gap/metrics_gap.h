#pragma once
// `hongsim gap --metrics MEASURED.yaml` (issue 14 §1): the gap workflow on measured numbers
// (gap/measured_metrics.h) instead of logs. Each metric is a residual channel whose noise floor
// is its stated uncertainty sigma, so the statistics are the textbook ones for independent
// Gaussian measurements — a chi-square, not the effective-sample machinery a log needs:
//   1. Compare   - z = (measured - simulated) / sigma per metric; the fit metrics' chi-square
//                  against its degrees of freedom.
//   2. Localise  - the metrics that disagree (|z| beyond the Bonferroni bound).
//   3. Name      - every library entry acting on the metrics' models is scanned over its
//                  physical range (a scalar at 6 points; a vector by secants at half range each
//                  way); the best few are fitted (Ceres, simulator in the loop) with the
//                  entries named so far, and the best fit is named if its chi-square drop is
//                  significant (likelihood ratio, chi-square with its parameter count). Steps
//                  repeat while the remainder is significant and degrees of freedom are left.
//   4. Add       - the named entries' fitted values and sigmas, written as a model overlay.
//   5. Shrink    - the held-out metrics' excess chi-square before and after.
// Verdicts as for logs: none (the fit metrics agree within their uncertainties), named (and the
// remainder agrees), unexplained (a significant remainder no entry removes).
#include "gap/gap_workflow.h"

namespace hongsim::gap {

// Uses options.metrics, out_dir, model_overlays, library, entries, threads, selection.alpha,
// max_iterations, quiet and plots.
GapResult run_metrics_gap(const GapOptions& options);

}  // namespace hongsim::gap
