#include "io/plot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "io/atomic_file.h"

extern char** environ;

namespace hongsim::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& png, const std::string& what) {
  throw std::runtime_error(png.string() + ": " + what);
}

// A gnuplot string literal. Single quotes because gnuplot expands `backquotes` inside
// double-quoted strings; a newline is spliced in by string concatenation ('a'."\n".'b').
std::string quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "''";
    } else if (c == '\n') {
      out += "'.\"\\n\".'";
    } else if (c != '\r') {
      out += c;
    }
  }
  out += '\'';
  return out;
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {  // gnuplot treats NaN as a missing point and breaks the line
    out += "NaN";
    return;
  }
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// gnuplot options per supported style; an allowlist because the style is pasted into
// the script.
const char* style_options(std::string_view style) {
  if (style == "lines") return "lines lw 1.5";
  if (style == "points") return "points pt 7 ps 0.6";
  if (style == "linespoints") return "linespoints lw 1.5 pt 7 ps 0.6";
  if (style == "steps") return "steps lw 1.5";
  return nullptr;
}

void validate(const std::filesystem::path& png, const PlotSpec& spec) {
  const std::string panel = spec.title.empty() ? "plot" : "plot '" + spec.title + "'";
  if (spec.width <= 0 || spec.height <= 0) fail(png, panel + ": width and height must be > 0");
  bool any_point = false;
  for (std::size_t index = 0; index < spec.series.size(); ++index) {
    const Series& s = spec.series[index];
    if (s.x.size() != s.y.size()) {
      fail(png, panel + ", series '" + s.label + "': x has " + std::to_string(s.x.size()) +
                    " values, y has " + std::to_string(s.y.size()));
    }
    if (!spec.zlabel.empty() && (index >= spec.z.size() || spec.z[index].size() != s.x.size())) {
      fail(png, panel + ", series '" + s.label + "': 3-D plot, x has " + std::to_string(s.x.size()) +
                    " values, z has " + std::to_string(index < spec.z.size() ? spec.z[index].size() : 0));
    }
    if (!style_options(s.style)) {
      fail(png, panel + ", series '" + s.label + "': unknown style '" + s.style +
                    "' (lines, points, linespoints, steps)");
    }
    for (std::size_t i = 0; i < s.x.size() && !any_point; ++i) {
      any_point = std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
    }
  }
  if (!any_point) fail(png, panel + ": no finite data points");
  for (const auto& range : {spec.xrange, spec.yrange, spec.zrange}) {
    if (range && !(std::isfinite(range->first) && std::isfinite(range->second) &&
                   range->first != range->second)) {
      fail(png, panel + ": axis range must be two different finite numbers");
    }
  }
}

std::string block_name(std::size_t panel, std::size_t series) {
  return "$P" + std::to_string(panel) + "S" + std::to_string(series);
}

void append_data_blocks(std::string& script, const PlotSpec& spec, std::size_t panel) {
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const Series& s = spec.series[i];
    script += block_name(panel, i) + " << EOD\n";
    const bool three_d = !spec.zlabel.empty();
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      append_number(script, s.x[k]);
      script += ' ';
      append_number(script, s.y[k]);
      if (three_d) {
        script += ' ';
        append_number(script, spec.z[i][k]);
      }
      script += '\n';
    }
    script += "EOD\n";
  }
}

void append_range(std::string& script, const char* axis,
                  const std::optional<std::pair<double, double>>& range) {
  script += "set ";
  script += axis;
  script += "range [";
  if (range) {
    append_number(script, range->first);
    script += ':';
    append_number(script, range->second);
  } else {
    script += "*:*";
  }
  script += "]\n";
}

// Every setting is stated, not inherited, so panels of a multiplot do not leak into each
// other.
void append_panel(std::string& script, const PlotSpec& spec, std::size_t panel) {
  script += "set title " + quote(spec.title) + "\n";
  script += "set xlabel " + quote(spec.xlabel) + "\n";
  script += "set ylabel " + quote(spec.ylabel) + "\n";
  script += "unset logscale\n";
  if (spec.logx) script += "set logscale x\n";
  if (spec.logy) script += "set logscale y\n";
  append_range(script, "x", spec.xrange);
  append_range(script, "y", spec.yrange);
  const bool three_d = !spec.zlabel.empty();
  if (three_d) {
    // One scale on all three axes: a flight path's height changes look as large as they are.
    script += "set zlabel " + quote(spec.zlabel) + " rotate parallel\nset view equal xyz\nset ticslevel 0\n"
              "set key inside top right\n";
    append_range(script, "z", spec.zrange);
  } else {
    script += "unset zlabel\nset view noequal\nset key below\n";
  }
  script += three_d ? "splot " : "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const Series& s = spec.series[i];
    if (i > 0) script += ", \\\n     ";
    script += block_name(panel, i) + (three_d ? " using 1:2:3 with " : " using 1:2 with ") + style_options(s.style);
    script += s.label.empty() ? std::string(" notitle") : " title " + quote(s.label);
  }
  script += "\n";
}

std::string preamble(const std::filesystem::path& output, int width, int height) {
  return "set terminal pngcairo noenhanced size " + std::to_string(width) + "," +
         std::to_string(height) + "\n" + "set encoding utf8\n" + "set output " +
         quote(output.string()) + "\n" +
         // %g: gnuplot's default prints log-axis ticks as 0.00000100; below: the key
         // never hides data.
         "set grid\nset format x '%g'\nset format y '%g'\nset key below\n";
}

// gnuplot's stderr as one line: its messages span lines (echoed command, caret, error).
std::string one_line(const std::string& text) {
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) {
      line.remove_prefix(1);
    }
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) {
      line.remove_suffix(1);
    }
    if (line.empty()) continue;
    if (!out.empty()) out += " | ";
    out += line;
  }
  constexpr std::size_t kMax = 2000;  // the end holds the error, keep that
  if (out.size() > kMax) out = "..." + out.substr(out.size() - kMax);
  return out.empty() ? "(no output on stderr)" : out;
}

// Runs `gnuplot script`; throws with gnuplot's stderr if it cannot be started or exits
// non-zero. posix_spawn, not system(): no shell, so no quoting of paths.
void run_gnuplot(const std::filesystem::path& png, const std::filesystem::path& script) {
  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) fail(png, std::string("pipe: ") + std::strerror(errno));

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);

  std::string arg0 = "gnuplot", arg1 = script.string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawn_err = ::posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err_pipe[1]);
  if (spawn_err != 0) {
    ::close(err_pipe[0]);
    if (spawn_err == ENOENT) fail(png, "gnuplot not found on PATH (apt install gnuplot-nox)");
    fail(png, std::string("cannot run gnuplot: ") + std::strerror(spawn_err));
  }

  std::string err_text;
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(err_pipe[0], buf, sizeof buf);
    if (n > 0) {
      err_text.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(err_pipe[0]);

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fail(png, "gnuplot failed: " + one_line(err_text));
  }
}

// True if the file's last 12 bytes are PNG's IEND chunk (length 0, type, CRC).
bool ends_with_png_end_chunk(const std::filesystem::path& file, std::uintmax_t size) {
  static const char kEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xae', '\x42', '\x60', '\x82'};
  if (size < sizeof kEnd) return false;
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(size - sizeof kEnd));
  char tail[sizeof kEnd];
  return static_cast<bool>(in.read(tail, sizeof tail)) && std::equal(tail, tail + sizeof tail, kEnd);
}

// ": No space left on device" if the filesystem holding `file` is full, else "" (gnuplot does
// not say why its output is short).
std::string full_disk_note(const std::filesystem::path& file) {
  struct statvfs st {};
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  return ::statvfs(dir.c_str(), &st) == 0 && st.f_bavail == 0 ? ": No space left on device" : "";
}

// Removes the script and an uncommitted PNG on every exit path.
struct TempFiles {
  std::filesystem::path script, png;
  ~TempFiles() {
    std::error_code ec;
    std::filesystem::remove(script, ec);
    std::filesystem::remove(png, ec);
  }
};

// `body` is the script after the preamble; it must not set the output.
void render(const std::filesystem::path& png, int width, int height, const std::string& body) {
  if (png.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(png.parent_path(), ec);
    if (ec) {
      fail(png, "cannot create directory " + png.parent_path().string() + ": " + ec.message());
    }
  }
  TempFiles temp;
  temp.png = temp_path_for(png);
  temp.script = temp.png;
  temp.script += ".gp";

  {
    std::ofstream out(temp.script, std::ios::binary | std::ios::trunc);
    out << preamble(temp.png, width, height) << body << "unset output\n";
    out.close();
    if (!out) fail(png, "cannot write " + temp.script.string());
  }
  run_gnuplot(png, temp.script);

  // gnuplot exits 0 when cairo's writes fail (a full disk): an empty PNG, or one without its
  // end chunk, must not reach the final path.
  std::error_code ec;
  const auto size = std::filesystem::file_size(temp.png, ec);
  if (size == 0 || ec) {
    fail(png, "gnuplot wrote no image" + full_disk_note(temp.png));
  }
  if (!ends_with_png_end_chunk(temp.png, size)) {
    fail(png, "gnuplot wrote a truncated image" + full_disk_note(temp.png));
  }
  commit_temp_file(temp.png, png);
}

}  // namespace

void plot_png(const std::filesystem::path& png, const PlotSpec& spec) {
  validate(png, spec);
  std::string body;
  append_data_blocks(body, spec, 0);
  append_panel(body, spec, 0);
  render(png, spec.width, spec.height, body);
}

void plot_grid_png(const std::filesystem::path& png, const std::vector<PlotSpec>& panels,
                   int rows, int cols, const std::string& title) {
  if (rows < 1 || cols < 1) fail(png, "grid needs at least one row and one column");
  if (panels.empty()) fail(png, "grid has no panels");
  if (panels.size() > static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) {
    fail(png, std::to_string(panels.size()) + " panels do not fit a " + std::to_string(rows) +
                  "x" + std::to_string(cols) + " grid");
  }
  int cell_width = 0, cell_height = 0;
  for (const PlotSpec& spec : panels) {
    validate(png, spec);
    cell_width = std::max(cell_width, spec.width);
    cell_height = std::max(cell_height, spec.height);
  }

  std::string body;
  for (std::size_t p = 0; p < panels.size(); ++p) append_data_blocks(body, panels[p], p);
  body += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) +
          " rowsfirst title " + quote(title) + "\n";
  for (std::size_t p = 0; p < panels.size(); ++p) append_panel(body, panels[p], p);
  body += "unset multiplot\n";
  render(png, cols * cell_width, rows * cell_height, body);
}

BoxStats box_stats(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("box_stats: no values");
  for (const double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("box_stats: non-finite value");
  }
  std::sort(values.begin(), values.end());
  const auto percentile = [&values](double p) {
    const double h = p * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
  };
  return {values.front(), percentile(0.25), percentile(0.5), percentile(0.75), values.back()};
}

void plot_map_png(const std::filesystem::path& png, const MapSpec& spec) {
  if (spec.x.size() < 2 || spec.y.size() < 2 || spec.z.size() != spec.y.size()) fail(png, "map: grid and z do not match");
  for (const auto& row : spec.z)
    if (row.size() != spec.x.size()) fail(png, "map: a row of z is not as long as x");
  // Blocks of constant x, as gnuplot's pm3d and contour expect (a blank line between them).
  std::string body = "$MAP << EOD\n";
  for (std::size_t ix = 0; ix < spec.x.size(); ++ix) {
    for (std::size_t iy = 0; iy < spec.y.size(); ++iy) {
      append_number(body, spec.x[ix]);
      body += ' ';
      append_number(body, spec.y[iy]);
      body += ' ';
      append_number(body, std::isfinite(spec.z[iy][ix]) ? spec.z[iy][ix] : NAN);
      body += '\n';
    }
    body += '\n';
  }
  body += "EOD\n$MARKS << EOD\n";
  for (const auto& [mx, my] : spec.marks) {
    append_number(body, mx);
    body += ' ';
    append_number(body, my);
    body += " 0\n";
  }
  body += "EOD\n";
  body += "set title " + quote(spec.title) + "\nset xlabel " + quote(spec.xlabel) + "\nset ylabel " + quote(spec.ylabel) +
          "\nset cblabel " + quote(spec.zlabel) + "\n";
  if (spec.logx) body += "set logscale x\n";
  body += "set view map\nset pm3d at b interpolate 2,2\nset palette rgbformulae 33,13,10\nset key at graph 0.98, graph 0.04 right bottom opaque box\n";
  if (!spec.contours.empty()) {
    body += "set contour base\nset cntrparam levels discrete ";
    for (std::size_t i = 0; i < spec.contours.size(); ++i) {
      if (i) body += ',';
      append_number(body, spec.contours[i]);
    }
    body += "\nset cntrlabel onecolor format '%g'\n";
  }
  body += "set xrange [";
  append_number(body, spec.x.front());
  body += ':';
  append_number(body, spec.x.back());
  body += "]\nset yrange [";
  append_number(body, spec.y.front());
  body += ':';
  append_number(body, spec.y.back());
  body += "]\n";
  body += "splot $MAP using 1:2:3 with pm3d nocontours notitle" +
          std::string(spec.contours.empty() ? "" : ", $MAP using 1:2:3 with lines lc rgb 'black' lw 1.5 nosurface notitle") +
          (spec.marks.empty() ? std::string() : ", $MARKS using 1:2:3 with points pt 7 ps 2.5 lc rgb 'black' nocontours title " +
                                                   quote(spec.mark_label.empty() ? "design" : spec.mark_label)) +
          "\n";
  render(png, spec.width, spec.height, body);
}

void plot_boxplot_png(const std::filesystem::path& png, const std::string& title,
                      const std::string& ylabel,
                      const std::vector<std::pair<std::string, std::vector<double>>>& groups) {
  if (groups.empty()) fail(png, "box plot has no groups");

  // Boxes are drawn from our own statistics with candlesticks rather than gnuplot's
  // boxplot style, so whiskers reach exactly min and max and quartiles are as documented.
  std::string body = "$BOX << EOD\n";
  std::string tics = "set xtics (";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& [label, values] = groups[g];
    BoxStats s{};
    try {
      s = box_stats(values);
    } catch (const std::invalid_argument& e) {
      fail(png, "box plot group '" + label + "': " + e.what());
    }
    body += std::to_string(g + 1);
    for (const double v : {s.min, s.q1, s.median, s.q3, s.max}) {
      body += ' ';
      append_number(body, v);
    }
    body += '\n';
    if (g > 0) tics += ", ";
    tics += quote(label) + " " + std::to_string(g + 1);
  }
  body += "EOD\n";
  body += tics + ")\n";
  body += "set title " + quote(title) + "\n";
  body += "set ylabel " + quote(ylabel) + "\n";
  body += "set xrange [0.4:" + std::to_string(groups.size()) + ".6]\n";
  body += "set grid noxtics ytics\n";
  body += "set boxwidth 0.5\n";
  body += "set style fill empty\n";
  // candlesticks columns: x, box low, whisker low, whisker high, box high.
  body += "plot $BOX using 1:3:2:6:5 with candlesticks whiskerbars 0.5 lw 1.5 notitle, \\\n"
          "     $BOX using 1:4:4:4:4 with candlesticks lt -1 lw 2.5 notitle\n";
  render(png, 900, 600, body);
}

}  // namespace hongsim::io
