#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/bench.h"
#include "bench/gap_bench.h"
#include "bench/paper_bench.h"
#include "bench/sweep_bench.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "io/json_file.h"
#include "render/render_bench.h"

namespace hongsim::cli {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Real-time factor of the test stand and of Hong He with all effects on "
                                          "vs bare mj_step on the same model (single thread); writes bench.json");
  struct Args {
    std::string out = "out/bench", models = "stand,hong_he,figure8_sea,figure8_sea_quasi_steady", modes = "effects,effects_off,bare";
    BenchOptions o;
    bool no_render = false, no_gap = false, no_sweep = false, no_paper = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--out", args->out, "output directory (bench.json)")->capture_default_str();
  cmd->add_option("--seconds", args->o.seconds, "wall time per stepping mode and model")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--models", args->models, "comma-separated: stand, hong_he, figure8_sea, figure8_cea, figure8_sea_quasi_steady")->capture_default_str();
  cmd->add_option("--steps", args->o.steps,
                  "exactly N timed steps per mode in one chunk instead of --seconds (for callgrind)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--throttle", args->o.throttle, "hover throttle C of every rotor")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--amplitude", args->o.stand_amplitude, "cyclic amplitude A on the stand")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--settle", args->o.settle_s, "simulated settling time with effects on before timing")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--modes", args->modes, "comma-separated stepping modes to time: effects, effects_off, bare")
      ->capture_default_str();
  cmd->add_flag("!--no-contact-gating", args->o.contact_gating,
                "run MuJoCo's collision detection on every step (for comparison)");
  cmd->add_flag("--quiet", args->o.quiet, "no progress output");
  cmd->add_flag("--no-render", args->no_render, "skip the off-screen render frames/s (640x480, 1280x720)");
  cmd->add_flag("--no-paper", args->no_paper, "skip the paper suite's wall time at both rotor fidelities (2 threads)");
  cmd->add_flag("--no-sweep", args->no_sweep, "skip the sweep's throughput with 1 and 2 workers (12 hover flights)");
  cmd->add_flag("--no-gap", args->no_gap, "skip the gap workflow's replay cost (ident_hover_sea, 5 s of flight)");
  cmd->callback([args] {
    io::require_writable_directory(args->out);
    BenchOptions o = args->o;
    o.models.clear();
    std::stringstream list(args->models);
    for (std::string name; std::getline(list, name, ',');)
      if (!name.empty()) o.models.push_back(name);
    if (o.models.empty()) throw std::runtime_error("bench: --models is empty");
    const char* mode_names[3] = {"effects", "effects_off", "bare"};
    for (bool& on : o.run_mode) on = false;
    std::stringstream modes(args->modes);
    for (std::string name; std::getline(modes, name, ',');) {
      int k = 0;
      while (k < 3 && name != mode_names[k]) ++k;
      if (k == 3) throw std::runtime_error("bench: unknown mode '" + name + "' (effects, effects_off, bare)");
      o.run_mode[k] = true;
    }
    const auto results = run_bench(o);
    print_bench_table(results);
    nlohmann::json render = nullptr;
    if (!args->no_render) {
      render = nlohmann::json::array();
      for (const auto& r : render::bench_render_standard()) {
        std::printf("render %dx%d: %.1f frames/s (%.1f ms CPU/frame, %s)\n", r.width, r.height, r.fps,
                    r.cpu_ms_per_frame, r.gl_renderer.c_str());
        render.push_back({{"width", r.width}, {"height", r.height}, {"frames_per_s", r.fps},
                          {"cpu_ms_per_frame", r.cpu_ms_per_frame}, {"target_fps_640x480", 25}});
      }
    }
    std::filesystem::create_directories(args->out);
    const auto path = std::filesystem::path(args->out) / "bench.json";
    write_bench_json(results, o, path, render);
    if (!args->no_gap) {
      const nlohmann::json g = bench_gap(5.0, 2);
      std::printf("gap: replay RTF %.1f (bare mj_step %.1f, ratio %.2f); %.2f s per library entry per simulated second "
                  "(%d sensitivity replays, 2 threads)\n",
                  g["replay_rtf"].get<double>(), g["bare_mj_step_rtf"].get<double>(), g["ratio_to_bare"].get<double>(),
                  g["s_per_entry_per_simulated_s"].get<double>(), g["sensitivity_replays"].get<int>());
      nlohmann::json doc = nlohmann::json::parse(std::ifstream(path));
      doc["gap"] = g;
      io::write_json(path, doc);
    }
    if (!args->no_sweep) {
      const nlohmann::json sw = bench_sweep(std::filesystem::read_symlink("/proc/self/exe"));
      std::printf("sweep: %d jobs, 1 worker %.1f jobs/min, 2 workers %.1f jobs/min: scaling %.2f (>= 1.8: %s)\n",
                  sw["workers_1"]["jobs"].get<int>(), sw["workers_1"]["jobs_per_min"].get<double>(),
                  sw["workers_2"]["jobs_per_min"].get<double>(), sw["scaling"].get<double>(),
                  sw["met"].get<bool>() ? "yes" : "NO");
      nlohmann::json doc = nlohmann::json::parse(std::ifstream(path));
      doc["sweep"] = sw;
      io::write_json(path, doc);
    }
    if (!args->no_paper) {
      const nlohmann::json p = bench_paper(2);
      std::printf("paper suite (%d runs, 2 threads): blade-resolved %.1f s, quasi-steady %.1f s (%.1fx)\n",
                  p["blade_resolved"]["runs"].get<int>(), p["blade_resolved"]["wall_s"].get<double>(),
                  p["quasi_steady"]["wall_s"].get<double>(), p["ratio"].get<double>());
      nlohmann::json doc = nlohmann::json::parse(std::ifstream(path));
      doc["paper"] = p;
      io::write_json(path, doc);
    }
    std::printf("bench: wrote %s\n", path.string().c_str());
  });
}

}  // namespace hongsim::cli
