// PNG plots, drawn by gnuplot (pngcairo). This is the project's one plotting path: every
// figure (stand sweeps, paper comparisons, gap reports) goes through these functions.
//
// Each call writes a gnuplot script (data inline) next to the PNG, runs `gnuplot` on it and
// renames the result into place, so a PNG on disk is always complete. All text is printed
// literally (gnuplot's "noenhanced" mode): underscores, quotes and backquotes are safe.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hongsim::io {

struct Series {
  std::string label;  // legend entry; empty for none
  std::vector<double> x, y;  // same length; NaN/inf points leave a gap
  std::string style = "lines";  // "lines", "points", "linespoints" or "steps"
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  // Non-empty: a 3-D plot (gnuplot splot, equal x/y scales); z[i] is series[i]'s third
  // coordinate, as long as its x.
  std::string zlabel;
  std::vector<std::vector<double>> z;
  std::optional<std::pair<double, double>> zrange;
  std::vector<Series> series;
  int width = 900, height = 600;  // pixels; in a grid, the size of one cell
  bool logx = false, logy = false;
  std::optional<std::pair<double, double>> xrange, yrange;  // autoscaled if unset
};

// Throws std::runtime_error naming the PNG if the spec is invalid (mismatched x/y sizes,
// unknown style, a panel without any finite point), gnuplot is missing, or gnuplot fails
// (its stderr is part of the message).
void plot_png(const std::filesystem::path& png, const PlotSpec& spec);

// `panels` laid out row by row on a rows x cols grid (gnuplot multiplot) under `title`.
// Each cell is as large as the largest panel's width/height.
void plot_grid_png(const std::filesystem::path& png, const std::vector<PlotSpec>& panels,
                   int rows, int cols, const std::string& title);

// A scalar field z(x, y) on a (possibly non-uniform) grid as a colour map with contour lines,
// and marked points (a design among its variants). z[iy][ix]; NaN cells are left blank.
struct MapSpec {
  std::string title, xlabel, ylabel, zlabel;
  std::vector<double> x, y;
  std::vector<std::vector<double>> z;
  std::vector<double> contours;                   // z levels drawn as labelled lines
  std::vector<std::pair<double, double>> marks;   // (x, y) points
  std::string mark_label;
  bool logx = false;
  int width = 900, height = 650;
};
// Throws std::runtime_error naming the PNG if the grid is inconsistent or gnuplot fails.
void plot_map_png(const std::filesystem::path& png, const MapSpec& spec);

// Five-number summary of a box plot, as in the paper's Fig. 11: whiskers at min and max,
// box from the 25th to the 75th percentile, line at the median. Percentiles interpolate
// linearly between order statistics (numpy's default, R type 7).
struct BoxStats {
  double min, q1, median, q3, max;
};
// Throws std::invalid_argument if `values` is empty or holds a non-finite value.
BoxStats box_stats(std::vector<double> values);

// One box per group, labelled on the x axis, in the given order.
void plot_boxplot_png(const std::filesystem::path& png, const std::string& title,
                      const std::string& ylabel,
                      const std::vector<std::pair<std::string, std::vector<double>>>& groups);

}  // namespace hongsim::io
