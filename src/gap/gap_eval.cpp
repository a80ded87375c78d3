#include "gap/gap_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>

#include "gap/effect_library.h"
#include "gap/gap_workflow.h"
#include "gap/stand_protocol.h"
#include "gap/replay.h"
#include "gap/synth.h"
#include "io/atomic_file.h"
#include "io/flight_log.h"
#include "io/json_file.h"
#include "io/read_file.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/scenario.h"

namespace hongsim::gap {
namespace {

constexpr const char* kNullFlight = "gap/ident_hover_sea.yaml";  // where null cases fly
constexpr const char* kNullStand = "stand/ident_stand.yaml";
constexpr double kMinDistance = 0.25;  // a hidden value lies at least this share of its range from absent

struct EvalCase {
  std::string id, kind, scenario;       // kind: entry | null | pair | out_of_library
  std::vector<std::string> hidden;      // library entries hidden (entry, pair)
  EffectOverlay truth;                  // on top of the nominal model
  std::vector<double> truth_values;     // entry cases: the fitted components' hidden values
  std::uint64_t seed = 1;
};

std::filesystem::path scenario_path(const std::string& rel) {
  return std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / rel;
}

// Every library entry's fitted parameters at their absent values, for the entries whose
// parameters the experiment's model has (the stand has no elevons, servos or airframe).
EffectOverlay nominal_overlay(const EffectLibrary& lib, const mjModel* m) {
  EffectOverlay o;
  for (const auto& e : lib.entries) {
    bool acts = true;
    for (const auto& p : e.parameters) acts = acts && has_param(m, p.key);
    if (acts) o = merge_overlays(o, entry_overlay(e, absent_values(e)));
  }
  return o;
}

ModelPtr experiment_model(const std::string& experiment) {
  if (is_stand_experiment(experiment)) {
    const StandProtocol p = load_stand_protocol(scenario_path(experiment));
    ModelPtr m = load_model(p.model);
    for (const auto& ov : p.overlays) apply_overlay_file(m.get(), ov);
    return m;
  }
  const Scenario s = load_scenario(scenario_path(experiment));
  ModelPtr m = load_model(s.model);
  for (const auto& ov : s.overlays) apply_overlay_file(m.get(), ov);
  return m;
}

std::vector<double> draw_hidden(const LibraryEntry& e, std::mt19937_64& rng) {
  const std::vector<double> absent = absent_values(e);
  std::vector<double> lo, hi;
  for (const auto& p : e.parameters)
    for (std::size_t i = 0; i < p.fitted_components().size(); ++i) {
      lo.push_back(p.lo);
      hi.push_back(p.hi);
    }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    std::vector<double> v(absent.size());
    double far = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
      far = std::max(far, std::fabs(v[i] - absent[i]) / (hi[i] - lo[i]));
    }
    if (far >= kMinDistance) return v;
  }
}

constexpr int kMaxRedraws = 10;

// The flight was lost: an attitude error above 60 deg anywhere in the measured log.
bool flight_lost(const std::filesystem::path& log_csv) {
  const io::FlightLog log = io::read_flight_log(log_csv, {"roll", "pitch", "sp_roll", "sp_pitch"});
  for (const char* a : {"roll", "pitch"}) {
    const auto& v = log.column(a);
    const auto& sp = log.column(std::string("sp_") + a);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::fabs(std::remainder(v[i] - sp[i], 2 * M_PI)) > M_PI / 3) return true;
  }
  return false;
}

// When the last record of a flight log was taken (s).
double log_end_s(const std::filesystem::path& log_csv) { return io::read_flight_log(log_csv, {"t"}).column("t").back(); }

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

nlohmann::json score_case(const EvalCase& c, const nlohmann::json& g, const EffectLibrary& lib) {
  nlohmann::json s;
  s["id"] = c.id;
  s["kind"] = c.kind;
  s["scenario"] = c.scenario;
  s["seed"] = c.seed;
  s["hidden"] = c.hidden;
  s["verdict"] = g["verdict"];
  s["first"] = g["ranking"].empty() ? nlohmann::json() : g["ranking"][0]["name"];
  s["named"] = nlohmann::json::array();
  for (const auto& n : g["named_effects"]) s["named"].push_back(n["name"]);
  s["shrink"] = g["shrink"];
  s["wall_s"] = g["wall_s"];
  s["replays"] = g["replays"];
  // What the verdict rules read, kept so a rule can be re-derived from finished cases.
  const auto& st = g["statistics"];
  s["statistics"] = {{"ms_over_floor_before", st["ms_over_floor_before"]}, {"p_before", st["p_before"]},
                     {"ms_over_floor_after_fit", st["ms_over_floor_after_fit"]}, {"p_after_fit", st["p_after_fit"]},
                     {"remaining_share_of_excess", st["remaining_share_of_excess"]}};
  auto named = [&](const std::string& name) {
    for (const auto& n : g["named_effects"])
      if (n["name"] == name) return true;
    return false;
  };
  if (c.kind == "entry") {
    const LibraryEntry& e = lib.entry(c.hidden[0]);
    s["named_first"] = g["verdict"] == "named" && s["first"] == e.name;
    s["truth"] = c.truth_values;
    const std::vector<double> absent = absent_values(e);
    for (const auto& n : g["named_effects"]) {
      if (n["name"] != e.name) continue;
      std::vector<double> fit, sigma;
      for (const auto& [k, v] : n["parameters"].items()) fit.push_back(v.get<double>());
      for (const auto& [k, v] : n["uncertainty"].items()) sigma.push_back(v.get<double>());
      // nlohmann's object iterates keys in order, the same order as the components' labels
      double err = 0, dist = 0;
      bool inside = fit.size() == c.truth_values.size();
      for (std::size_t i = 0; i < fit.size() && i < c.truth_values.size(); ++i) {
        err += (fit[i] - c.truth_values[i]) * (fit[i] - c.truth_values[i]);
        dist += (c.truth_values[i] - absent[i]) * (c.truth_values[i] - absent[i]);
        inside = inside && std::fabs(fit[i] - c.truth_values[i]) <= 1.96 * sigma[i];
      }
      s["fit"] = fit;
      s["sigma"] = sigma;
      s["relative_error"] = std::sqrt(err / std::max(dist, 1e-300));
      s["truth_inside_95"] = inside;
      s["parameter_ok"] = s["relative_error"].get<double>() <= 0.2 || inside;
    }
    if (!s.contains("parameter_ok")) s["parameter_ok"] = false;
  } else if (c.kind == "null") {
    s["ok"] = g["verdict"] == "none";
  } else if (c.kind == "pair") {
    s["ok"] = named(c.hidden[0]) && named(c.hidden[1]);
  } else {
    s["ok"] = g["verdict"] == "unexplained";
  }
  return s;
}

// The plan: every case of the options, in a fixed order (entries, nulls, pairs, out of library),
// filtered by --only and --case.
// The entries the plan hides: --entries, else the whole library.
std::vector<std::string> plan_entries(const GapEvalOptions& o, const EffectLibrary& lib) {
  std::vector<std::string> names = o.entries;
  if (names.empty())
    for (const auto& e : lib.entries) names.push_back(e.name);
  return names;
}

std::vector<EvalCase> plan_cases(const GapEvalOptions& o, const EffectLibrary& lib) {
  std::vector<EvalCase> cases;
  for (const auto& name : plan_entries(o, lib)) {
    const LibraryEntry& e = lib.entry(name);
    const int index = static_cast<int>(&e - lib.entries.data());
    for (int k = 1; k <= o.seeds; ++k) {
      std::mt19937_64 rng(1000003ULL * k + index);
      EvalCase c;
      c.kind = "entry";
      c.id = name + "_" + std::to_string(k);
      c.scenario = e.experiments.front();
      c.hidden = {name};
      c.truth_values = draw_hidden(e, rng);
      c.truth = entry_overlay(e, c.truth_values);
      c.seed = 100 + k;
      cases.push_back(c);
    }
  }
  const int nulls = o.null_cases < 0 ? o.seeds : o.null_cases;
  for (int k = 1; k <= nulls; ++k) {
    cases.push_back({"null_" + std::to_string(k), "null", kNullFlight, {}, {}, {}, 200ULL + k});
    cases.push_back({"null_stand_" + std::to_string(k), "null", kNullStand, {}, {}, {}, 250ULL + k});
  }
  if (o.pairs) {
    // Two effects on different axes: thrust (mass) with the rate sensor; roll trim with a drift.
    const std::vector<std::pair<std::string, std::string>> pairs = {{"mass_error", "gyro_bias"},
                                                                     {"rotor_thrust_loss", "steady_wind"}};
    for (int k = 1; k <= o.seeds; ++k)
      for (std::size_t p = 0; p < pairs.size(); ++p) {
        std::mt19937_64 rng(7000003ULL * k + p);
        EvalCase c{"pair_" + pairs[p].first + "+" + pairs[p].second + "_" + std::to_string(k), "pair", "gap/ident_hover_sea.yaml",
                   {pairs[p].first, pairs[p].second}, {}, {}, 300ULL + 10 * k + p};
        for (const auto& n : c.hidden) c.truth = merge_overlays(c.truth, entry_overlay(lib.entry(n), draw_hidden(lib.entry(n), rng)));
        cases.push_back(c);
      }
  }
  if (o.out_of_library) {
    // MJCF parameters no library entry touches: the blades' collective pitch (+1.5 deg: more
    // thrust per throttle, which no entry can give), the elevons' chord (x0.6: less authority in
    // the air, under CEA), and a uniform inflow instead of Pitt-Peters (changes the cyclic moment).
    const std::vector<std::tuple<std::string, std::string, EffectOverlay>> ool = {
        {"collective", "gap/ident_hover_sea.yaml", {{"blade_element", {{"collective_offset_deg", {1.5}}}}}},
        {"elevon_chord", "gap/ident_hover_cea.yaml", {{"wing_aero", {{"elevon.chord", {0.036}}}}}},
        {"uniform_inflow", "gap/ident_hover_sea.yaml", {{"induced_inflow", {{"model", {1}}}}}},
        // On the stand: the same collective change (no entry adds thrust per throttle there either).
        {"stand_collective", kNullStand, {{"blade_element", {{"collective_offset_deg", {1.5}}}}}}};
    for (int k = 1; k <= o.seeds; ++k)
      for (std::size_t p = 0; p < ool.size(); ++p)
        cases.push_back({"ool_" + std::get<0>(ool[p]) + "_" + std::to_string(k), "out_of_library", std::get<1>(ool[p]), {},
                         std::get<2>(ool[p]), {}, 400ULL + 10 * k + p});
  }

  if (o.only != "all") {
    if (o.only != "flight" && o.only != "stand") throw std::runtime_error("gap-eval: --only must be all, flight or stand");
    std::vector<EvalCase> kept;
    for (const auto& c : cases)
      if (is_stand_experiment(c.scenario) == (o.only == "stand")) kept.push_back(c);
    cases = kept;
  }
  if (!o.cases.empty()) {
    std::vector<EvalCase> kept;
    for (const auto& id : o.cases) {
      const auto it = std::find_if(cases.begin(), cases.end(), [&](const EvalCase& c) { return c.id == id; });
      if (it == cases.end()) throw std::runtime_error("gap-eval: --case " + id + " is not a case of this plan (see --list-cases)");
      kept.push_back(*it);
    }
    cases = kept;
  }
  return cases;
}

}  // namespace

std::vector<std::string> gap_eval_case_ids(const GapEvalOptions& o) {
  std::vector<std::string> ids;
  for (const EvalCase& c : plan_cases(o, load_library(bundled_library_path()))) ids.push_back(c.id);
  return ids;
}

nlohmann::json run_gap_eval(const GapEvalOptions& o) {
  const EffectLibrary lib = load_library(bundled_library_path());
  std::filesystem::create_directories(o.out_dir);
  // The nominal model per kind of experiment: flights and the stand.
  const EffectOverlay nominal_flight = nominal_overlay(lib, experiment_model(kNullFlight).get());
  const EffectOverlay nominal_stand = nominal_overlay(lib, experiment_model(kNullStand).get());
  const auto nominal_flight_path = o.out_dir / "nominal.yaml", nominal_stand_path = o.out_dir / "nominal_stand.yaml";
  write_overlay_file(nominal_flight_path, nominal_flight, "gap-eval's nominal model: every library entry at its absent value");
  write_overlay_file(nominal_stand_path, nominal_stand,
                     "gap-eval's nominal stand model: every library entry the stand has at its absent value");

  const std::vector<EvalCase> cases = plan_cases(o, lib);
  nlohmann::json scores = nlohmann::json::array();
  int pending = 0;  // cases not finished (summary_only)
  int stale_scores = 0;  // of them, flights scored with the other model setting
  std::map<std::string, int> pending_by_kind;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const EvalCase& c = cases[i];
    const auto dir = o.out_dir / "cases" / c.id;
    const auto score_file = dir / "score.json";
    if (std::filesystem::exists(score_file)) {  // resume: keep a finished case, retry a failed one
      nlohmann::json done = nlohmann::json::parse(io::read_file(score_file));
      // A flight case scored with the other model setting (scores before session 16 carry
      // none: their model was noisy) is run again; a summary counts it as still to run.
      const bool stale = !is_stand_experiment(c.scenario) && !done.contains("error") &&
                         done.value("model_noise", true) != o.model_noise;
      if (stale) ++stale_scores;
      // A summary counts a failed case as an error, not as one still to run.
      if (!stale && (!done.contains("error") || o.summary_only)) {
        scores.push_back(done);
        continue;
      }
    }
    if (o.summary_only) {
      ++pending;
      ++pending_by_kind[c.kind];
      continue;
    }
    if (!o.quiet) std::fprintf(stderr, "hongsim gap-eval: case %zu/%zu %s\n", i + 1, cases.size(), c.id.c_str());
    nlohmann::json s;
    try {
      const bool stand = is_stand_experiment(c.scenario);
      const EffectOverlay& nominal = stand ? nominal_stand : nominal_flight;
      // Synthesises the case's record with `truth` hidden, from `seed`, into `out`.
      auto synth = [&](const EffectOverlay& truth, std::uint64_t seed, const std::filesystem::path& out) {
        if (stand) {
          StandSynthOptions so;
          so.protocol = scenario_path(c.scenario);
          so.seed = seed;
          so.out_dir = out;
          so.truth_inline = merge_overlays(nominal, truth);
          return synthesize_stand(so);
        }
        SynthOptions so;
        so.scenario = scenario_path(c.scenario);
        so.sets = o.sets;
        so.quiet = true;
        so.seed = seed;
        so.out_dir = out;
        so.truth_inline = merge_overlays(nominal, truth);
        return synthesize(so);
      };
      // A hidden value can be one this aircraft's controllers cannot fly with (a 40 ms ESC lag
      // flips it over in the pre-roll): a lost flight is no measurement anyone would fit, so
      // such a value is recorded and another drawn. (A stand cannot be lost.)
      EvalCase drawn = c;
      nlohmann::json lost = nlohmann::json::array();
      std::filesystem::path measured;
      for (int attempt = 0;; ++attempt) {
        measured = synth(drawn.truth, c.seed, dir / "measured");
        if (stand || !flight_lost(measured)) break;
        lost.push_back(drawn.kind == "entry" ? nlohmann::json(drawn.truth_values) : nlohmann::json(drawn.id));
        if (drawn.kind != "entry" || attempt >= kMaxRedraws)
          throw std::runtime_error("the hidden effect loses the aircraft (attitude error > 60 deg)");
        std::mt19937_64 rng(c.seed * 7919 + attempt);
        drawn.truth_values = draw_hidden(lib.entry(c.hidden[0]), rng);
        drawn.truth = entry_overlay(lib.entry(c.hidden[0]), drawn.truth_values);
      }
      const auto holdout = synth(drawn.truth, c.seed + 50000, dir / "holdout");
      GapOptions go;
      go.measured = measured;
      go.holdout = holdout;
      (stand ? go.stand_protocol : go.scenario) = scenario_path(c.scenario);
      if (!stand) {
        go.sets = o.sets;
        // A scenario that stops itself (the transition at its final speed) may end its records
        // before its duration, the sooner the more the hidden effect helps it along: the
        // workflow then takes the shorter record's length as the duration.
        const double end = std::min(log_end_s(measured), log_end_s(holdout));
        if (end < load_scenario(scenario_path(c.scenario), o.sets).duration_s - 1e-3)
          go.sets.push_back("duration=" + std::to_string(end));
      }
      go.model_overlays = {stand ? nominal_stand_path : nominal_flight_path};
      go.entries = o.library_entries;
      go.out_dir = dir / "gap";
      go.threads = o.threads;
      go.selection.bootstrap = o.bootstrap;
      go.model_noise = o.model_noise;
      go.quiet = true;
      go.plots = false;
      const GapResult r = run_gap(go);
      s = score_case(drawn, r.json, lib);
      s["lost_draws"] = lost;
      if (!stand) s["model_noise"] = go.model_noise;
    } catch (const std::exception& e) {
      s = {{"id", c.id}, {"kind", c.kind}, {"error", e.what()}};
    }
    io::write_json(score_file, s);
    scores.push_back(s);
    if (!o.quiet) std::fprintf(stderr, "  -> %s\n", s.dump().substr(0, 300).c_str());
  }

  // Aggregate.
  nlohmann::json per_entry = nlohmann::json::object();
  std::vector<double> shrinks;
  nlohmann::json null_by_experiment = nlohmann::json::object();
  int null_n = 0, null_ok = 0, pair_n = 0, pair_ok = 0, ool_n = 0, ool_ok = 0, errors = 0;
  for (const auto& s : scores) {
    if (s.contains("error")) { ++errors; continue; }
    const std::string kind = s["kind"];
    if (kind == "entry") {
      auto& e = per_entry[s["hidden"][0].get<std::string>()];
      if (e.is_null()) e = {{"cases", 0}, {"named_first", 0}, {"parameter_ok", 0}, {"shrinks", nlohmann::json::array()}};
      e["cases"] = e.value("cases", 0) + 1;
      e["named_first"] = e.value("named_first", 0) + (s["named_first"].get<bool>() ? 1 : 0);
      e["parameter_ok"] = e.value("parameter_ok", 0) + (s["parameter_ok"].get<bool>() ? 1 : 0);
      e["shrinks"].push_back(s["shrink"]);
      if (s.contains("relative_error")) e["relative_errors"].push_back(s["relative_error"]);
      shrinks.push_back(s["shrink"].get<double>());
    } else if (kind == "null") {
      ++null_n; null_ok += s["ok"].get<bool>();
      auto& k = null_by_experiment[s["scenario"].get<std::string>()];
      if (k.is_null()) k = {{"cases", 0}, {"none", 0}};
      k["cases"] = k["cases"].get<int>() + 1;
      k["none"] = k["none"].get<int>() + (s["ok"].get<bool>() ? 1 : 0);
    } else if (kind == "pair") {
      ++pair_n; pair_ok += s["ok"].get<bool>();
    } else {
      ++ool_n; ool_ok += s["ok"].get<bool>();
    }
  }
  // The rates are judged on every identifiable entry of the plan, each with all its seeds.
  bool all_entries_ok = true, all_entries_run = true;
  int identifiable = 0;
  for (const auto& name : plan_entries(o, lib)) {
    const std::string& why = lib.entry(name).not_identifiable;
    if (!why.empty()) {
      per_entry[name]["not_identifiable"] = why;
      continue;
    }
    ++identifiable;
    if (!per_entry.contains(name) || per_entry[name]["cases"].get<int>() < o.seeds) all_entries_run = false;
  }
  for (auto& [name, e] : per_entry.items()) {
    if (!e.contains("cases")) continue;  // not identifiable and not run
    const double n = e["cases"].get<double>();
    e["named_first_rate"] = e["named_first"].get<double>() / n;
    e["parameter_ok_rate"] = e["parameter_ok"].get<double>() / n;
    e["median_shrink"] = median(e["shrinks"].get<std::vector<double>>());
    e["median_relative_error"] = e.contains("relative_errors") ? median(e["relative_errors"].get<std::vector<double>>()) : NAN;
    if (!e.contains("not_identifiable"))
      all_entries_ok = all_entries_ok && e["named_first_rate"].get<double>() >= 0.9 && e["parameter_ok_rate"].get<double>() >= 0.9;
  }
  nlohmann::json j;
  j["entries"] = per_entry;
  j["median_shrink"] = median(shrinks);
  j["null"] = {{"cases", null_n}, {"none_rate", null_n ? double(null_ok) / null_n : NAN}, {"false_alarm_rate", null_n ? 1 - double(null_ok) / null_n : NAN},
               {"by_experiment", null_by_experiment}};
  j["pairs"] = {{"cases", pair_n}, {"both_named_rate", pair_n ? double(pair_ok) / pair_n : NAN}};
  j["out_of_library"] = {{"cases", ool_n}, {"unexplained_rate", ool_n ? double(ool_ok) / ool_n : NAN}};
  j["errors"] = errors;
  // A rate is null where nothing is measured (not measured is not met). A passing rate is also
  // null until every case it covers is scored; a failing one reads as failing at once.
  auto judged = [](bool measured, bool ok, bool complete) {
    return !measured || (ok && !complete) ? nlohmann::json() : nlohmann::json(ok);
  };
  auto kind_rate = [&](const std::string& kind, int n, int ok, double rate) {
    return judged(n > 0, n > 0 && double(ok) / n >= rate, pending_by_kind[kind] == 0);
  };
  j["identifiable_entries"] = identifiable;
  j["requirements"] = {{"entries_named_first_90_and_parameter_90", judged(true, all_entries_ok, all_entries_run)},
                       {"identifiable_entries_14", identifiable >= 14},
                       {"median_shrink_50", judged(!shrinks.empty(), median(shrinks) >= 0.5, true)},
                       {"null_none_95", kind_rate("null", null_n, null_ok, 0.95)},
                       {"pairs_80", kind_rate("pair", pair_n, pair_ok, 0.8)},
                       {"out_of_library_80", kind_rate("out_of_library", ool_n, ool_ok, 0.8)}};
  j["pending"] = pending;
  j["pending_rescored"] = stale_scores;
  j["cases"] = scores;
  j["options"] = {{"seeds", o.seeds}, {"sets", o.sets}, {"bootstrap", o.bootstrap}, {"model_noise", o.model_noise}};
  io::write_json(o.out_dir / "gap_eval.json", j);

  std::ostringstream md;
  md << "| entry | cases | named first | parameter within 20 % or 95 % CI | median rel. error | median held-out shrink |\n"
        "|---|---|---|---|---|---|\n";
  auto pct = [](double v) { char b[32]; std::snprintf(b, sizeof b, "%.0f %%", 100 * v); return std::string(std::isfinite(v) ? b : "-"); };
  auto small_pct = [](double v) { char b[32]; std::snprintf(b, sizeof b, "%.2g %%", 100 * v); return std::string(std::isfinite(v) ? b : "-"); };
  for (const auto& [name, e] : per_entry.items()) {
    if (!e.contains("cases")) continue;
    md << "| " << name << (e.contains("not_identifiable") ? " (not identifiable)" : "") << " | " << e["cases"].get<int>()
       << " | " << pct(e["named_first_rate"].get<double>()) << " | "
       << pct(e["parameter_ok_rate"].get<double>()) << " | "
       << (e["median_relative_error"].is_number() ? small_pct(e["median_relative_error"].get<double>()) : "-") << " | "
       << pct(e["median_shrink"].get<double>()) << " |\n";
  }
  md << "\n";
  for (const auto& [name, e] : per_entry.items())
    if (e.contains("not_identifiable"))
      md << "Not identifiable (counted against the 14): `" << name << "`: " << e["not_identifiable"].get<std::string>()
         << "\n\n";
  md << "null: " << null_ok << "/" << null_n << " 'no missing effect found'; pairs: " << pair_ok << "/" << pair_n
     << " both named; out of library: " << ool_ok << "/" << ool_n << " 'unexplained'; errors: " << errors;
  if (pending) md << "; not run yet: " << pending << " case(s)";
  if (pending && stale_scores) md << " (" << stale_scores << " of them scored with the other model noise setting, to run again)";
  md << "\n";
  io::write_file_atomically(o.out_dir / "gap_eval.md", md.str());
  return j;
}

}  // namespace hongsim::gap
