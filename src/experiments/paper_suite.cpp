#include "experiments/paper_suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"
#include "io/flight_log.h"
#include "io/json_file.h"
#include "io/one_line.h"
#include "io/plot.h"
#include "sim/metrics.h"
#include "sim/progress.h"
#include "stand/parallel_jobs.h"

namespace hongsim {
namespace {

std::string fmt(const std::optional<double>& v, int digits = 2) {
  if (!v || !std::isfinite(*v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << *v;
  return os.str();
}

void plot_pair(const std::filesystem::path& png, const std::string& title, const std::string& signal,
               const std::string& unit, const std::map<std::string, io::FlightLog>& logs,
               const std::vector<std::string>& runs) {
  io::PlotSpec p;
  p.title = title;
  p.xlabel = "t (s)";
  p.ylabel = signal + " (" + unit + ")";
  for (const auto& r : runs) {
    auto it = logs.find(r);
    if (it == logs.end()) continue;
    p.series.push_back({r, it->second.column("t"), metric_signal(it->second, signal), "lines"});
  }
  if (!p.series.empty()) io::plot_png(png, p);
}

void write_figures(const std::filesystem::path& dir, const std::map<std::string, io::FlightLog>& logs) {
  const std::filesystem::path fig = dir / "figures";
  std::filesystem::create_directories(fig);
  plot_pair(fig / "takeoff_att_pitch_error.png", "Take-off in attitude mode: pitch error (paper Fig. 6)", "pitch_err",
            "deg", logs, {"takeoff_att_cea_ground", "takeoff_att_cea_pedestal", "takeoff_att_sea_ground"});
  plot_pair(fig / "takeoff_pos_x_error.png", "Take-off in position mode: x error (paper Fig. 7)", "x_err", "m", logs,
            {"takeoff_pos_cea", "takeoff_pos_sea"});
  plot_pair(fig / "takeoff_pos_pitch_error.png", "Take-off in position mode: pitch error (paper Fig. 7)", "pitch_err",
            "deg", logs, {"takeoff_pos_cea", "takeoff_pos_sea"});
  plot_pair(fig / "wind_hover_x_error.png", "Hover under balanced fan wind: x error (paper Fig. 11b)", "x_err", "m",
            logs, {"wind_hover_cea", "wind_hover_sea"});
  plot_pair(fig / "wind_hover_pitch_error.png", "Hover under balanced fan wind: pitch error", "pitch_err", "deg", logs,
            {"wind_hover_cea", "wind_hover_sea"});
  plot_pair(fig / "wind_step_x_yaw_error.png", "Forward steps, one-sided fan: yaw error (paper Fig. 12)", "yaw_err",
            "deg", logs, {"wind_step_x_cea", "wind_step_x_sea"});
  plot_pair(fig / "wind_step_y_yaw_error.png", "Lateral steps, one-sided fan: yaw error (paper Fig. 13)", "yaw_err",
            "deg", logs, {"wind_step_y_cea", "wind_step_y_sea"});
  plot_pair(fig / "transition_pitch.png", "Transition to fixed-wing flight: pitch (paper Fig. 14)", "pitch", "deg",
            logs, {"transition_sea"});
  plot_pair(fig / "transition_speed.png", "Transition to fixed-wing flight: speed", "speed", "m/s", logs,
            {"transition_sea"});
  // Figure of eight: box plots of the absolute errors (paper Fig. 10) and the top view (Fig. 9).
  if (logs.count("figure8_sea") && logs.count("figure8_cea")) {
    auto window = [&](const std::string& run, const std::string& signal, double scale) {
      const io::FlightLog& log = logs.at(run);
      const auto& t = log.column("t");
      const auto v = metric_signal(log, signal);
      std::vector<double> out;
      for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= 2 && t[i] <= 27) out.push_back(std::fabs(v[i]) * scale);
      return out;
    };
    io::plot_boxplot_png(fig / "figure8_position_error_box.png", "Figure of eight: |position error| (paper Fig. 10)",
                         "cm", {{"SEA", window("figure8_sea", "pos_err_norm", 100)},
                                {"CEA", window("figure8_cea", "pos_err_norm", 100)}});
    io::plot_boxplot_png(fig / "figure8_yaw_error_box.png", "Figure of eight: |yaw error| (paper Fig. 10)", "deg",
                         {{"SEA", window("figure8_sea", "yaw_err", 1)}, {"CEA", window("figure8_cea", "yaw_err", 1)}});
    io::PlotSpec top;
    top.title = "Figure of eight, top view (paper Fig. 9)";
    top.xlabel = "x (m)";
    top.ylabel = "y (m)";
    top.width = top.height = 700;
    const io::FlightLog& sea = logs.at("figure8_sea");
    top.series.push_back({"reference", sea.column("sp_pos_x"), sea.column("sp_pos_y"), "lines"});
    top.series.push_back({"SEA", sea.column("pos_x"), sea.column("pos_y"), "lines"});
    const io::FlightLog& cea = logs.at("figure8_cea");
    top.series.push_back({"CEA", cea.column("pos_x"), cea.column("pos_y"), "lines"});
    io::plot_png(fig / "figure8_top_view.png", top);

    io::PlotSpec view3d = top;
    view3d.title = "Figure of eight in 3-D";
    view3d.zlabel = "z (m)";
    view3d.width = 900;
    view3d.z = {sea.column("sp_pos_z"), sea.column("pos_z"), cea.column("pos_z")};
    view3d.zrange = std::make_pair(0.0, 1.5);  // from the floor
    io::plot_png(fig / "figure8_3d.png", view3d);
  }
}

// The summary table's last column: the direction, or for a model check its agreement.
std::string last_column(const PaperComparison& c) {
  if (c.direction_matches) return *c.direction_matches ? "yes" : "**no**";
  if (c.agrees) {
    std::ostringstream os;
    os << "(model check) within " << std::lround(100 * *c.agree_within) << " %: " << (*c.agrees ? "yes" : "**no**");
    return os.str();
  }
  return "(SEA only)";
}

}  // namespace

std::vector<PaperComparison> read_paper_index(const std::filesystem::path& index) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(index.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(index.string() + ": " + e.what());
  }
  std::vector<PaperComparison> out;
  const auto dir = index.parent_path();
  auto number = [](const YAML::Node& n) -> std::optional<double> {
    if (!n || n.IsNull()) return std::nullopt;
    return n.as<double>();
  };
  for (const auto& c : root["comparisons"]) {
    PaperComparison p;
    p.id = c["id"].as<std::string>();
    p.metric = c["metric"].as<std::string>();
    p.better = c["better"] ? c["better"].as<std::string>() : "";
    p.sea = dir / c["sea"].as<std::string>();
    if (c["cea"]) p.cea = dir / c["cea"].as<std::string>();
    p.paper_sea = number(c["paper_sea"]);
    p.paper_cea = number(c["paper_cea"]);
    p.cea_over_sea_min = number(c["cea_over_sea_min"]);
    p.sea_over_cea_max = number(c["sea_over_cea_max"]);
    p.sea_min = number(c["sea_min"]);
    p.sea_max = number(c["sea_max"]);
    p.required_direction = c["required_direction"] && c["required_direction"].as<bool>();
    if (c["reference"]) p.reference = dir / c["reference"].as<std::string>();
    p.reference_over_cea_min = number(c["reference_over_cea_min"]);
    if (p.reference.empty() != !p.reference_over_cea_min)
      throw std::runtime_error(index.string() + ": comparison " + p.id +
                               ": 'reference' and 'reference_over_cea_min' go together");
    p.agree_within = number(c["agree_within"]);
    if (p.agree_within && !p.paper_sea)
      throw std::runtime_error(index.string() + ": comparison " + p.id + ": 'agree_within' needs 'paper_sea'");
    if (c["why"]) p.why = c["why"].as<std::string>();
    for (const auto& kv : c) {
      static const std::set<std::string> known = {
          "id",           "metric",  "better", "sea", "cea", "paper_sea", "paper_cea", "cea_over_sea_min",
          "sea_over_cea_max", "sea_min", "sea_max", "required_direction", "reference", "reference_over_cea_min",
          "agree_within", "why"};
      const std::string key = kv.first.as<std::string>();
      if (!known.count(key))
        throw std::runtime_error(index.string() + ":" + std::to_string(kv.first.Mark().line + 1) + ": comparison " +
                                 p.id + ": unknown key '" + io::quoted(key) + "'");
    }
    out.push_back(p);
  }
  return out;
}

PaperResult run_paper_suite(const PaperOptions& o) {
  const std::filesystem::path index =
      o.index.empty() ? std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "paper.yaml" : o.index;
  PaperResult result;
  result.comparisons = read_paper_index(index);
  std::vector<std::filesystem::path> files;
  std::set<std::string> seen;
  for (const auto& c : result.comparisons)
    for (const auto& f : {c.sea, c.cea, c.reference})
      if (!f.empty() && seen.insert(f.string()).second) files.push_back(f);
  // Load everything first: a bad scenario fails before any simulation time is spent.
  std::vector<std::string> overrides = o.overrides;
  if (!o.rotor_model.empty()) overrides.push_back("rotor_model=" + o.rotor_model);
  std::vector<Scenario> scenarios;
  for (const auto& f : files) scenarios.push_back(load_scenario(f, overrides));
  const auto started = std::chrono::steady_clock::now();

  result.runs.resize(scenarios.size());
  Progress progress("hongsim paper", static_cast<int>(scenarios.size()), o.quiet);
  run_parallel(static_cast<int>(scenarios.size()), o.threads, [&](int i) {
    RunOptions ro;
    ro.out_dir = o.out_dir / scenarios[i].name;
    ro.quiet = true;
    if (o.observer_for) ro.observer = o.observer_for(scenarios[i]);
    // A run that fails (e.g. diverges) is reported, not fatal: the others still count.
    try {
      result.runs[i] = run_scenario(scenarios[i], ro);
      if (o.on_run_finished) o.on_run_finished(scenarios[i]);
    } catch (const std::exception& e) {
      result.runs[i].name = scenarios[i].name;
      result.runs[i].error = e.what();
      std::fprintf(stderr, "hongsim paper: %s\n", e.what());
    }
    progress.advance();
  });
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::map<std::string, const RunResult*> by_file;
  for (std::size_t i = 0; i < files.size(); ++i) by_file[files[i].string()] = &result.runs[i];
  auto value = [&](const std::filesystem::path& f, const std::string& metric) -> std::optional<double> {
    if (f.empty() || !by_file.at(f.string())->error.empty()) return std::nullopt;
    for (const auto& m : by_file.at(f.string())->metrics)
      if (m.id == metric) return std::isnan(m.value) ? std::nullopt : std::optional<double>(m.value);
    throw std::runtime_error("paper: scenario " + f.string() + " has no metric '" + metric + "'");
  };
  nlohmann::json comparisons = nlohmann::json::array();
  for (auto& c : result.comparisons) {
    c.sim_sea = value(c.sea, c.metric);
    c.sim_cea = value(c.cea, c.metric);
    c.sim_reference = value(c.reference, c.metric);
    if (c.sim_sea && c.sim_cea && !c.better.empty())
      c.direction_matches = c.better == "sea_lower" ? *c.sim_sea < *c.sim_cea : *c.sim_sea > *c.sim_cea;
    if (c.sim_sea) {
      bool met = true, any = false;
      if (c.required_direction && c.direction_matches) { any = true; met = met && *c.direction_matches; }
      if (c.reference_over_cea_min && c.sim_reference && c.sim_cea) {
        any = true;
        met = met && *c.sim_reference >= *c.reference_over_cea_min * *c.sim_cea;
      }
      if (c.cea_over_sea_min && c.sim_cea) { any = true; met = met && *c.sim_cea >= *c.cea_over_sea_min * *c.sim_sea; }
      if (c.sea_over_cea_max && c.sim_cea) { any = true; met = met && *c.sim_sea <= *c.sea_over_cea_max * *c.sim_cea; }
      if (c.sea_min) { any = true; met = met && *c.sim_sea >= *c.sea_min; }
      if (c.sea_max) { any = true; met = met && *c.sim_sea <= *c.sea_max; }
      if (any) c.requirement_met = met;
      if (c.agree_within) c.agrees = std::fabs(*c.sim_sea - *c.paper_sea) <= *c.agree_within * std::fabs(*c.paper_sea);
    }
    auto j = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    comparisons.push_back({{"id", c.id}, {"sim_sea", j(c.sim_sea)}, {"sim_cea", j(c.sim_cea)},
                           {"paper_sea", j(c.paper_sea)}, {"paper_cea", j(c.paper_cea)},
                           {"direction_matches", c.direction_matches ? nlohmann::json(*c.direction_matches)
                                                                     : nlohmann::json(nullptr)},
                           {"requirement_met", c.requirement_met ? nlohmann::json(*c.requirement_met)
                                                                 : nlohmann::json(nullptr)},
                           {"agrees", c.agrees ? nlohmann::json(*c.agrees) : nlohmann::json(nullptr)},
                           {"why", c.why}});
  }
  std::map<std::string, io::FlightLog> logs;
  for (const auto& r : result.runs)
    if (r.error.empty()) logs.emplace(r.name, io::read_flight_log(r.log_csv));
  write_figures(o.out_dir, logs);

  // How hard the elevons work: saturation is the paper's explanation, the deflection
  // percentiles show how close a run came to it.
  struct Deflection { double p95_deg, max_deg; };
  std::map<std::string, Deflection> deflection;
  for (const auto& [name, log] : logs) {
    std::vector<double> d;
    for (const char* col : {"servo_cmd1", "servo_cmd2"})
      for (double v : log.column(col)) d.push_back(std::fabs(v) * 180 / M_PI);
    std::sort(d.begin(), d.end());
    if (!d.empty()) deflection[name] = {d[static_cast<std::size_t>(0.95 * (d.size() - 1))], d.back()};
  }
  nlohmann::json saturation, p95 = nlohmann::json::object(), peak = nlohmann::json::object(),
                             failures = nlohmann::json::object(), metrics = nlohmann::json::object();
  for (const auto& r : result.runs) {
    saturation[r.name] = r.elevon_saturated_fraction;
    metrics[r.name] = nlohmann::json::object();
    for (const auto& m : r.metrics)
      metrics[r.name][m.id] = std::isfinite(m.value) ? nlohmann::json(m.value) : nlohmann::json(nullptr);
    if (deflection.count(r.name)) {
      p95[r.name] = deflection.at(r.name).p95_deg;
      peak[r.name] = deflection.at(r.name).max_deg;
    }
    if (!r.error.empty()) failures[r.name] = r.error;
  }
  io::write_json(o.out_dir / "paper.json",
                 {{"rotor_model", o.rotor_model.empty() ? "as_scenarios" : o.rotor_model},
                  {"wall_time_s", result.wall_time_s}, {"metrics", metrics},
                  {"comparisons", comparisons}, {"elevon_saturated_fraction", saturation},
                  {"elevon_command_p95_deg", p95}, {"elevon_command_max_deg", peak}, {"failed_runs", failures}});

  std::ostringstream md;
  md << "# hongsim paper: SEA vs CEA, simulation next to the paper\n\n"
     << "Every experiment of the paper's section IV, flown in simulation with the same metric definitions "
        "(median and maximum of absolute errors over the same windows). The simulation is not the aircraft: "
        "expect the same direction and similar ratios, not the same numbers. How close the model is to the "
        "real hardware, measured where measurements exist (Table I, PULSAR's stand), and what the evidence "
        "supports: docs/validation.md (`hongsim gap --metrics measured/*.yaml`).\n\n"
     << "| comparison | sim SEA | sim CEA | paper SEA | paper CEA | direction as in the paper |\n"
     << "|---|---|---|---|---|---|\n";
  int matches = 0, counted = 0;
  for (const auto& c : result.comparisons) {
    md << "| " << c.id << " | " << fmt(c.sim_sea) << " | " << fmt(c.sim_cea) << " | " << fmt(c.paper_sea) << " | "
       << fmt(c.paper_cea) << " | "
       << last_column(c) << " |\n";
    if (c.direction_matches) { ++counted; matches += *c.direction_matches; }
  }
  md << "\n" << matches << " of " << counted << " SEA/CEA comparisons go the paper's way.\n\n";
  md << "## Required outcomes (issue 3)\n\n| comparison | requirement | met |\n|---|---|---|\n";
  for (const auto& c : result.comparisons) {
    if (!c.requirement_met) continue;
    std::ostringstream req;
    if (c.cea_over_sea_min) req << "CEA >= " << *c.cea_over_sea_min << " x SEA ";
    if (c.sea_over_cea_max) req << "SEA <= " << *c.sea_over_cea_max << " x CEA ";
    if (c.sea_min) req << "SEA >= " << *c.sea_min << " ";
    if (c.sea_max) req << "SEA <= " << *c.sea_max << " ";
    if (c.required_direction) req << (c.better == "sea_lower" ? "SEA < CEA " : "SEA > CEA ");
    if (c.reference_over_cea_min)
      req << c.reference.stem().string() << " (" << fmt(c.sim_reference) << ") >= " << *c.reference_over_cea_min
          << " x CEA ";
    md << "| " << c.id << " | " << req.str() << "| " << (*c.requirement_met ? "yes" : "**no**") << " |\n";
  }
  const auto disagrees = [](const PaperComparison& c) {
    return (c.direction_matches && !*c.direction_matches) || (c.requirement_met && !*c.requirement_met) ||
           (c.agrees && !*c.agrees);
  };
  md << "\n## Where the simulation disagrees with the paper, and why\n\n";
  for (const auto& c : result.comparisons)
    if (disagrees(c)) md << "- **" << c.id << "**: " << (c.why.empty() ? "(no explanation recorded)" : c.why) << "\n";
  // A reason recorded on a comparison that agrees says what the agreement hangs on.
  md << "\n## What the agreements hang on\n\n";
  for (const auto& c : result.comparisons)
    if (!disagrees(c) && !c.why.empty()) md << "- **" << c.id << "**: " << c.why << "\n";
  md << "\n"
     << "## Elevon saturation (the paper's explanation, measured)\n\n"
     << "| run | share of time with an elevon at its limit | elevon command, 95th percentile (deg) | "
        "largest (deg) |\n|---|---|---|---|\n";
  for (const auto& r : result.runs) {
    md << "| " << r.name << " | "
       << (r.error.empty() ? fmt(100 * r.elevon_saturated_fraction, 1) + " %" : "failed: " + r.error);
    if (deflection.count(r.name))
      md << " | " << fmt(deflection.at(r.name).p95_deg, 1) << " | " << fmt(deflection.at(r.name).max_deg, 1);
    else
      md << " | - | -";
    md << " |\n";
  }
  md << "\n## Figures\n\n";
  for (const char* f : {"takeoff_att_pitch_error", "takeoff_pos_x_error", "takeoff_pos_pitch_error",
                        "figure8_top_view", "figure8_3d", "figure8_position_error_box", "figure8_yaw_error_box",
                        "wind_hover_x_error", "wind_hover_pitch_error", "wind_step_x_yaw_error",
                        "wind_step_y_yaw_error", "transition_pitch", "transition_speed"})
    if (std::filesystem::exists(o.out_dir / "figures" / (std::string(f) + ".png")))
      md << "![" << f << "](figures/" << f << ".png)\n";
  io::write_file_atomically(o.out_dir / "report.md", md.str());
  return result;
}

}  // namespace hongsim
