#include <cstdio>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "stand/design_map.h"
#include "stand/stand_report.h"
#include "stand/stand_sweep.h"

namespace hongsim::cli {

void add_stand_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("stand", "Virtual swashplateless test stand: sweep A, phi, C and axial inflow; "
                                          "fit K_a and gamma0; validate the mixer's hinge-dynamics assumptions");
  struct Args {
    std::string out = "out/stand", model;
    std::vector<std::string> overlays;
    bool quick = false, no_encoder = false, quiet = false, sensitivity = false;
    int threads = 2;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--out", args->out, "output directory (stand.json, report.md, PNG plots)")->capture_default_str();
  cmd->add_option("--model", args->model, "stand MJCF (default: bundled mjcf/test_stand.xml)")->check(CLI::ExistingFile);
  cmd->add_option("--overlay", args->overlays, "model overlay YAML over the stand model, e.g. a gap fit's overlay.yaml (repeatable)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--quick", args->quick, "reduced sweep (3 throttles, 4 amplitudes, 2 inflows) for tests");
  cmd->add_flag("--sensitivity", args->sensitivity,
                "instead of the sweep: K_a, gamma0, linear range and thrust loss against each rotor parameter, and a "
                "map over the hub-to-blade inertia ratio and the skew (design_map.md)");
  cmd->add_flag("--no-encoder", args->no_encoder, "drive the law with the true rotor angle instead of the AS5600");
  cmd->add_option("--threads", args->threads, "worker threads")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress output");
  cmd->callback([args] {
    io::require_writable_directory(args->out);
    if (args->sensitivity) {
      DesignMapOptions d;
      d.model = args->model;
      d.overlays.assign(args->overlays.begin(), args->overlays.end());
      d.threads = args->threads;
      d.quiet = args->quiet;
      const DesignMap map = run_design_map(d);
      write_design_map(map, args->out);
      std::printf("stand --sensitivity: K_a %.2f N m, gamma0 %.1f deg, collective lag mode %.3f /rev -> %s/design_map.md\n",
                  map.bundled.k_a_n_m, map.bundled.gamma0_deg, map.bundled.collective_per_rev, args->out.c_str());
      return;
    }
    StandSweepOptions o;
    o.model = args->model;
    o.overlays.assign(args->overlays.begin(), args->overlays.end());
    o.threads = args->threads;
    o.quiet = args->quiet;
    o.rig.use_encoder = !args->no_encoder;
    if (args->quick) {
      o.thrust_fractions = {0.7, 1.0, 1.25};
      o.amplitudes = {0, 0.05, 0.1, 0.2};
      o.n_phases = 4;
      o.inflows_m_s = {0, 6};
      o.convergence_dts = {2e-4, 1e-4, 5e-5};
    }
    const StandSweepResult r = run_stand_sweep(o);
    write_stand_outputs(r, o, args->out);
    std::printf("stand: hover C=%.3f, K_a=%.2f N m, gamma0=%.1f deg, collective lag mode %.3f/rev -> %s/report.md\n",
                r.hover_throttle, [&] {
                  for (const auto& t : r.throttles) if (t.thrust_fraction == 1.0) return t.k_a.slope;
                  return 0.0; }(),
                [&] { for (const auto& t : r.throttles) if (t.thrust_fraction == 1.0) return t.phase.gamma0_deg;
                  return 0.0; }(),
                [&] { const RotorMode* m = find_mode(hover_modes(r), "lag_collective"); return m ? m->per_rev : 0.0; }(),
                args->out.c_str());
  });
}

}  // namespace hongsim::cli
