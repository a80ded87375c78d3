#pragma once
// The readers of outside input that the fuzz targets drive (issue 16 §1), one entry point for
// the targets and for the regression test that replays every input they ever crashed on
// (tests/fuzz_regression_test.cpp, fuzz/regressions/<reader>/). hongsim's readers take paths,
// as the CLI does: the input is written to a private file first.
//
// The rule every reader must keep: bad input is a std::exception whose message says what is
// wrong in bounded length (the CLI prints it as one line, io::one_line); never a crash, a
// sanitizer report, a hang or unbounded memory (libFuzzer and the sanitizers catch those).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "gap/measured_log.h"
#include "gap/measured_metrics.h"
#include "gap/stand_log.h"
#include "io/one_line.h"
#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/model_overlay.h"
#include "sim/quasi_steady_model.h"
#include "sim/scenario.h"
#include "sweep/sweep_spec.h"

namespace hongsim::fuzz {

enum class Reader { scenario, overlay, flight_log, stand_log, sweep_spec, mjcf, measured_metrics };

// This process's own folder for the inputs, in memory where there is /dev/shm; removed at exit.
inline const std::filesystem::path& scratch_dir() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                                              : std::filesystem::temp_directory_path();
      path = base / ("hongsim_fuzz_" + std::to_string(getpid()));
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

inline std::filesystem::path write_input(const std::string& name, std::string_view data) {
  const std::filesystem::path p = scratch_dir() / name;
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) std::abort();
  if (!data.empty() && std::fwrite(data.data(), 1, data.size(), f) != data.size()) std::abort();
  std::fclose(f);
  return p;
}

// Inputs for readers that follow a reference to a second file (a scenario's base:, a sweep's
// base scenario): the part after the first "\n---8<---\n" is that file, "base.yaml".
inline std::pair<std::string_view, std::string_view> split_two(std::string_view data) {
  constexpr std::string_view kCut = "\n---8<---\n";
  const auto at = data.find(kCut);
  if (at == std::string_view::npos) return {data, {}};
  return {data.substr(0, at), data.substr(at + kCut.size())};
}

// The message as the CLI prints it must say something, in bounded length: quoted input is
// cut to 80 bytes (io::quoted), so no message needs 1 kB.
inline bool message_ok(const std::string& what) {
  const std::string line = io::one_line(what);
  return !line.empty() && line.size() <= 1024;
}

// Feeds one input to a reader: nothing if it was accepted, else its error message.
inline std::optional<std::string> feed(Reader reader, std::string_view data) {
  try {
    switch (reader) {
      case Reader::scenario: {
        const auto [main, base] = split_two(data);
        write_input("base.yaml", base);
        load_scenario(write_input("scenario.yaml", main));
        break;
      }
      case Reader::overlay: {
        static const ModelPtr bundled = load_model(bundled_model("hong_he.xml"));
        ModelPtr m(mj_copyModel(nullptr, bundled.get()));
        apply_overlay_file(m.get(), write_input("overlay.yaml", data));
        break;
      }
      case Reader::flight_log:
        gap::read_measured_log(write_input("log.csv", data), 0.05);
        break;
      case Reader::stand_log:
        gap::read_stand_log(write_input("stand.csv", data), 0.01);
        break;
      case Reader::sweep_spec: {
        const auto [spec, base] = split_two(data);
        write_input("base.yaml", base);
        const sweep::SweepSpec s = sweep::load_sweep_spec(write_input("sweep.yaml", spec));
        for (const auto& job : sweep::expand_jobs(s)) sweep::job_arguments(s, job, scratch_dir() / "out");
        break;
      }
      case Reader::measured_metrics: {
        // A run metric names a scenario: the part after the cut is "base.yaml".
        const auto [metrics, scenario] = split_two(data);
        write_input("base.yaml", scenario);
        gap::load_measured_metrics(write_input("metrics.yaml", metrics));
        break;
      }
      case Reader::mjcf: {
        // MuJoCo's parser and the <custom> catalogue; then what reads the model's structure.
        const auto file = write_input("model.xml", data);
        ModelPtr m = load_model(file);
        if (!find_rotors(m.get()).empty()) {
          QuasiSteadyRotorParams p;
          p.speed_rad_s = {500};
          p.cyclic_gain = {1};
          p.cyclic_phase_deg = {0};
          p.cyclic_tau_s = {0.04};
          p.thrust_loss_per_moment2 = p.torque_rise_per_moment2 = {0};
          quasi_steady_mjcf(file, p);
        }
        break;
      }
    }
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace hongsim::fuzz
