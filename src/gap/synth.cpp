#include "gap/synth.h"

#include "gap/measurement.h"
#include "gap/replay.h"
#include "gap/stand_log.h"
#include "gap/stand_protocol.h"
#include "io/json_file.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace hongsim::gap {
namespace {

// The hidden truth: the overlay files, then the inline effects, written to DIR/truth/.
EffectOverlay write_truth_overlay(const std::vector<std::filesystem::path>& files, const EffectOverlay& inline_effects,
                                  const std::filesystem::path& out_dir, const std::string& command) {
  EffectOverlay truth;
  for (const auto& f : files) truth = merge_overlays(truth, read_overlay_file(f));
  truth = merge_overlays(truth, inline_effects);
  std::filesystem::create_directories(out_dir / "truth");
  write_overlay_file(out_dir / "truth" / "overlay.yaml", truth,
                     "hidden truth of a " + command + " run: the gap workflow never reads this folder");
  return truth;
}

// DIR/truth/truth.json: the seed, the experiment (`kind`: scenario | protocol) and the hidden values.
void write_truth_json(const std::filesystem::path& out_dir, std::uint64_t seed, const char* kind,
                      const std::filesystem::path& experiment, const std::vector<std::string>& sets, const EffectOverlay& truth) {
  nlohmann::json t;
  t["seed"] = seed;
  t[kind] = experiment.string();
  t["sets"] = sets;
  t["effects"] = nlohmann::json::object();
  for (const auto& [effect, params] : truth)
    for (const auto& [key, values] : params) t["effects"][effect + "." + key] = values;
  io::write_json(out_dir / "truth" / "truth.json", t);
}

}  // namespace

std::filesystem::path synthesize(const SynthOptions& o) {
  const Scenario s = load_scenario(o.scenario, o.sets);
  const EffectOverlay truth = write_truth_overlay(o.truth, o.truth_inline, o.out_dir, "hongsim synth");

  Scenario flown = s;
  flown.effects = merge_overlays(s.effects, truth);
  RunOptions ro;
  ro.out_dir = o.out_dir / "truth" / "simulator";  // the simulator's own (truth) log stays with the truth
  ro.seed = o.seed;
  ro.quiet = o.quiet;
  ro.plots = false;
  const RunResult r = run_scenario(flown, ro);
  const io::FlightLog measured = measure(io::read_flight_log(r.log_csv), o.noise, o.seed);
  const auto log_csv = o.out_dir / "log.csv";
  write_measured_log(log_csv, measured);

  nlohmann::json side;
  side["source"] = "hongsim synth";
  side["scenario"] = s.file.string();
  side["name"] = s.name;
  side["columns"] = measured.columns;
  const MeasurementNoise& nz = o.noise;
  side["measurement"] = {{"mocap_rate_hz", nz.mocap_rate_hz}, {"position_sigma_m", nz.position_sigma_m},
                         {"attitude_sigma_rad", nz.attitude_sigma_rad}, {"velocity_sigma_m_s", nz.velocity_sigma_m_s},
                         {"encoder_bits", nz.encoder_bits}, {"battery_v_sigma", nz.battery_v_sigma},
                         {"battery_a_sigma", nz.battery_a_sigma}};
  if (nz.imu_readings) side["measurement"]["imu_readings"] = true;
  side["rows"] = measured.rows();
  io::write_json(o.out_dir / "log.json", side);

  write_truth_json(o.out_dir, o.seed, "scenario", s.file, o.sets, truth);
  return log_csv;
}

std::filesystem::path synthesize_stand(const StandSynthOptions& o) {
  const StandProtocol p = load_stand_protocol(o.protocol, o.sets);
  const EffectOverlay truth = write_truth_overlay(o.truth, o.truth_inline, o.out_dir, "hongsim synth --stand");

  const StandNoise nz;
  const io::FlightLog measured = run_stand_protocol(p, truth, o.seed, &nz);
  const auto log_csv = o.out_dir / "log.csv";
  write_stand_log(log_csv, measured);

  // What the stand's operator knows: the protocol and the instruments, not the truth.
  nlohmann::json side;
  side["source"] = "hongsim synth --stand";
  side["protocol"] = p.file.string();
  side["name"] = p.name;
  side["model"] = p.model.string();
  side["columns"] = measured.columns;
  side["rates"] = {{"load_cell_hz", p.load_cell_rate_hz}};
  side["duration_s"] = p.duration_s();
  side["gamma0_deg"] = p.gamma0_deg;
  side["measurement"] = {{"force_sigma_n", nz.force_sigma_n}, {"torque_sigma_n_m", nz.torque_sigma_n_m},
                         {"encoder_bits", nz.encoder_bits}, {"battery_v_sigma", nz.battery_v_sigma},
                         {"battery_a_sigma", nz.battery_a_sigma}};
  side["rows"] = measured.rows();
  io::write_json(o.out_dir / "log.json", side);

  write_truth_json(o.out_dir, o.seed, "protocol", p.file, o.sets, truth);
  return log_csv;
}

}  // namespace hongsim::gap
