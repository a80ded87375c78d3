#include "io/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>
#include "support/scratch_dir.h"
#include "support/error_of.h"

namespace fs = std::filesystem;
using hongsim::io::box_stats;
using hongsim::io::BoxStats;
using hongsim::io::plot_boxplot_png;
using hongsim::io::plot_grid_png;
using hongsim::io::plot_png;
using hongsim::io::PlotSpec;
using hongsim::io::Series;

namespace {

using hongsim::testing_support::error_of;

using hongsim::testing_support::ScratchDir;
using hongsim::testing_support::slurp;

struct PngSize {
  std::uint32_t width = 0, height = 0;
};

// Checks the PNG signature and reads the size from the IHDR chunk, which must come first.
PngSize png_size(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_GT(bytes.size(), 33u) << p;
  if (bytes.size() <= 33) return {};
  EXPECT_TRUE(std::equal(signature, signature + 8, bytes.begin())) << p;
  EXPECT_EQ(std::string(bytes.begin() + 12, bytes.begin() + 16), "IHDR") << p;
  const auto be32 = [&](std::size_t at) {
    return std::uint32_t(bytes[at]) << 24 | std::uint32_t(bytes[at + 1]) << 16 |
           std::uint32_t(bytes[at + 2]) << 8 | std::uint32_t(bytes[at + 3]);
  };
  return {be32(16), be32(20)};
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

PlotSpec sine_spec() {
  PlotSpec spec;
  spec.title = "pitch_rate step: it's \"SEA\" vs `CEA` @x $1 \\n";
  spec.xlabel = "t [s]";
  spec.ylabel = "rate_y [rad/s]";
  Series a{"sp_rate_y", {}, {}, "steps"};
  Series b{"rate_y (sim)", {}, {}, "lines"};
  Series c{"rate_y (measured)", {}, {}, "points"};
  Series d{"", {}, {}, "linespoints"};
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.01;
    a.x.push_back(t), a.y.push_back(t < 0.5 ? 0.0 : 1.0);
    b.x.push_back(t), b.y.push_back(std::sin(t * 3));
    c.x.push_back(t), c.y.push_back(i == 50 ? std::nan("") : std::sin(t * 3) + 0.05);
    d.x.push_back(t), d.y.push_back(-0.5 * t);
  }
  spec.series = {a, b, c, d};
  return spec;
}

}  // namespace

TEST(IoPlot, WritesPngOfRequestedSizeAndNoTempFiles) {
  ScratchDir dir("single");
  PlotSpec spec = sine_spec();
  spec.width = 640;
  spec.height = 480;
  const fs::path png = dir.path / "figs" / "step.png";  // parent created
  plot_png(png, spec);
  const PngSize size = png_size(png);
  EXPECT_EQ(size.width, 640u);
  EXPECT_EQ(size.height, 480u);
  EXPECT_EQ(entries(png.parent_path()), std::vector<std::string>{"step.png"});
}

TEST(IoPlot, ThreeDimensionalPlotNeedsAThirdCoordinatePerSeries) {
  ScratchDir dir("three_d");
  PlotSpec spec;
  spec.title = "helix";
  spec.xlabel = "x (m)";
  spec.ylabel = "y (m)";
  spec.zlabel = "z (m)";
  spec.width = 500;
  spec.height = 400;
  Series helix{"helix", {}, {}, "lines"};
  std::vector<double> z;
  for (int i = 0; i < 100; ++i) {
    helix.x.push_back(std::cos(0.1 * i));
    helix.y.push_back(std::sin(0.1 * i));
    z.push_back(0.01 * i);
  }
  spec.series = {helix};
  const fs::path png = dir.path / "helix.png";
  EXPECT_NE(error_of([&] { plot_png(png, spec); }).find("z has 0"), std::string::npos);
  spec.z = {z};
  plot_png(png, spec);
  EXPECT_EQ(png_size(png).width, 500u);
}

TEST(IoPlot, LogScalesAndRanges) {
  ScratchDir dir("log");
  PlotSpec spec;
  spec.title = "convergence";
  spec.logx = spec.logy = true;
  spec.xrange = {{1e-6, 1e-3}};
  spec.yrange = {{1e-9, 1.0}};
  Series s{"err", {1e-6, 1e-5, 1e-4, 1e-3}, {1e-8, 1e-6, 1e-4, 1e-2}, "linespoints"};
  spec.series = {s};
  plot_png(dir.path / "conv.png", spec);
  const PngSize size = png_size(dir.path / "conv.png");
  EXPECT_EQ(size.width, 900u);
  EXPECT_EQ(size.height, 600u);
}

TEST(IoPlot, GridIsCellsTimesPanelSize) {
  ScratchDir dir("grid");
  PlotSpec a = sine_spec();
  a.width = 400;
  a.height = 300;
  PlotSpec b = a;
  b.title = "second_panel";
  b.logy = true;  // must not leak into the third panel
  b.series = {Series{"pos", {1, 2, 3}, {1, 10, 100}}};
  PlotSpec c = a;
  c.title = "third";
  c.series = {Series{"neg", {1, 2, 3}, {-1, -2, -3}}};
  const fs::path png = dir.path / "grid.png";
  plot_grid_png(png, {a, b, c}, 2, 2, "SEA vs CEA: figure_of_eight");
  const PngSize size = png_size(png);
  EXPECT_EQ(size.width, 800u);
  EXPECT_EQ(size.height, 600u);
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"grid.png"});

  EXPECT_EQ(error_of([&] { plot_grid_png(png, {a, b, c}, 1, 2, ""); }),
            png.string() + ": 3 panels do not fit a 1x2 grid");
}

TEST(IoPlot, BoxPlotPng) {
  ScratchDir dir("box");
  std::vector<double> sea, cea;
  for (int i = 0; i < 500; ++i) {
    sea.push_back(0.14 + 0.05 * std::sin(i * 0.37));
    cea.push_back(0.15 + 0.08 * std::cos(i * 0.11));
  }
  const fs::path png = dir.path / "box.png";
  plot_boxplot_png(png, "position error norm", "|e_p| [m]", {{"SEA", sea}, {"CEA", cea}});
  const PngSize size = png_size(png);
  EXPECT_EQ(size.width, 900u);
  EXPECT_EQ(size.height, 600u);

  EXPECT_EQ(error_of([&] { plot_boxplot_png(png, "t", "y", {{"SEA", sea}, {"empty", {}}}); }),
            png.string() + ": box plot group 'empty': box_stats: no values");
}

TEST(IoPlot, BoxStatsAreMinQuartilesMedianMax) {
  const BoxStats odd = box_stats({5, 1, 4, 2, 3});
  EXPECT_EQ(odd.min, 1);
  EXPECT_EQ(odd.q1, 2);
  EXPECT_EQ(odd.median, 3);
  EXPECT_EQ(odd.q3, 4);
  EXPECT_EQ(odd.max, 5);
  const BoxStats even = box_stats({4, 3, 2, 1});  // numpy.percentile: 1.75, 2.5, 3.25
  EXPECT_DOUBLE_EQ(even.q1, 1.75);
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_DOUBLE_EQ(even.q3, 3.25);
  const BoxStats one = box_stats({7});
  EXPECT_EQ(one.min, 7);
  EXPECT_EQ(one.max, 7);
  EXPECT_THROW(box_stats({}), std::invalid_argument);
  EXPECT_THROW(box_stats({1, std::nan("")}), std::invalid_argument);
}

TEST(IoPlot, InvalidSpecsAreRejectedByName) {
  ScratchDir dir("invalid");
  const fs::path png = dir.path / "bad.png";
  PlotSpec spec;
  spec.title = "t";
  spec.series = {Series{"s", {1, 2}, {1}}};
  EXPECT_EQ(error_of([&] { plot_png(png, spec); }),
            png.string() + ": plot 't', series 's': x has 2 values, y has 1");
  spec.series = {Series{"s", {1, 2}, {1, 2}, "bars"}};
  EXPECT_EQ(error_of([&] { plot_png(png, spec); }),
            png.string() +
                ": plot 't', series 's': unknown style 'bars' (lines, points, linespoints, steps)");
  spec.series = {Series{"s", {1, 2}, {std::nan(""), std::nan("")}}};
  EXPECT_EQ(error_of([&] { plot_png(png, spec); }),
            png.string() + ": plot 't': no finite data points");
  EXPECT_FALSE(fs::exists(png));
}

TEST(IoPlot, GnuplotFailureCarriesItsStderrAndKeepsOldPng) {
  ScratchDir dir("gpfail");
  const fs::path png = dir.path / "fig.png";
  plot_png(png, sine_spec());
  const auto before = fs::file_size(png);

  PlotSpec spec;
  spec.title = "log of negatives";
  spec.logx = true;  // gnuplot cannot place x <= 0 on a log axis
  spec.series = {Series{"s", {-1, -2}, {1, 2}}};
  const std::string msg = error_of([&] { plot_png(png, spec); });
  EXPECT_EQ(msg.rfind(png.string() + ": gnuplot failed: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("line "), std::string::npos) << msg;  // gnuplot's own diagnostic
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(fs::file_size(png), before);
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"fig.png"});
}

TEST(IoPlot, MissingGnuplotIsAClearError) {
  ScratchDir dir("nognuplot");
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir.path / "empty_bin").c_str(), 1);
  const std::string msg = error_of([&] { plot_png(dir.path / "x.png", sine_spec()); });
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(msg, (dir.path / "x.png").string() +
                     ": gnuplot not found on PATH (apt install gnuplot-nox)");
  EXPECT_TRUE(fs::is_empty(dir.path));
}
