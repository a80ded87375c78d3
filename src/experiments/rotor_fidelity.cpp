#include "experiments/rotor_fidelity.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "io/atomic_file.h"
#include "io/json_file.h"

namespace hongsim {
namespace {

using nlohmann::json;

std::string fmt(const json& v, int digits = 3) {
  if (!v.is_number()) return "-";
  std::ostringstream os;
  os << std::setprecision(digits) << std::fixed << v.get<double>();
  return os.str();
}

// The paper's verdict on one comparison: the direction, then the required outcome.
std::string verdict(const json& c) {
  std::string out = c["direction_matches"].is_boolean() ? (c["direction_matches"].get<bool>() ? "paper's way" : "reversed")
                                                         : "-";
  if (c["requirement_met"].is_boolean()) out += c["requirement_met"].get<bool>() ? ", met" : ", not met";
  return out;
}

const json& find_comparison(const json& paper, const std::string& id) {
  for (const auto& c : paper.at("comparisons"))
    if (c.at("id") == id) return c;
  throw std::runtime_error("paper.json has no comparison '" + id + "'");
}

}  // namespace

int write_rotor_fidelity_comparison(const json& blade, const json& reduced, const std::filesystem::path& out_dir) {
  std::ostringstream md;
  json out = {{"comparisons", json::array()}, {"metrics", json::array()}};
  md << "# The paper's experiments at both rotor fidelities\n\n"
     << "blade_resolved: the jointed hubs, the cyclic moment emerging from the blades' lead-lag motion. "
        "quasi_steady: the mixer's own model of the rotor (K_a A in the direction phi - gamma0 with the "
        "lead-lag mode's first-order lag, thrust and torque maps), calibrated on the same stand "
        "(mjcf/stand.json). The flight software, the airframe and every other effect are the same. Where they "
        "agree, the mixer's assumptions carry the closed loop; where a verdict or a metric moves, the hinge "
        "dynamics that the mixer leaves out change the outcome.\n\n"
     << "## The paper's comparisons\n\n"
     << "| comparison | SEA blade-resolved | SEA quasi-steady | CEA blade-resolved | CEA quasi-steady | "
        "verdict blade-resolved | verdict quasi-steady |\n|---|---|---|---|---|---|---|\n";
  int changed = 0;
  for (const auto& b : blade.at("comparisons")) {
    const std::string id = b.at("id");
    const json& q = find_comparison(reduced, id);
    const bool differs = verdict(b) != verdict(q);
    changed += differs;
    md << "| " << id << " | " << fmt(b["sim_sea"]) << " | " << fmt(q["sim_sea"]) << " | " << fmt(b["sim_cea"]) << " | "
       << fmt(q["sim_cea"]) << " | " << verdict(b) << " | " << (differs ? "**" + verdict(q) + "**" : verdict(q))
       << " |\n";
    out["comparisons"].push_back({{"id", id}, {"blade_resolved", b}, {"quasi_steady", q}, {"verdict_changed", differs}});
  }
  md << "\n" << changed << " of " << blade.at("comparisons").size()
     << " verdicts change with the rotor model.\n\n"
     << "## Every metric\n\n"
     << "Bold: the fidelities differ by more than " << 100 * kFidelityMoves
     << " % of the blade-resolved value.\n\n| run | metric | blade-resolved | quasi-steady | ratio |\n|---|---|---|---|---|\n";
  int moved = 0;
  for (const auto& [run, metrics] : blade.at("metrics").items()) {
    if (!reduced.at("metrics").contains(run)) continue;
    for (const auto& [id, value] : metrics.items()) {
      const json& other = reduced["metrics"][run].contains(id) ? reduced["metrics"][run][id] : json(nullptr);
      bool moves = false;
      std::string ratio = "-";
      if (value.is_number() && other.is_number()) {
        const double bv = value.get<double>(), qv = other.get<double>();
        moves = std::fabs(qv - bv) > kFidelityMoves * std::fabs(bv) && std::fabs(qv - bv) > kFidelityFloor;
        if (bv != 0) ratio = fmt(json(qv / bv), 2);
      }
      moved += moves;
      const std::string b = moves ? "**" + fmt(value) + "**" : fmt(value);
      const std::string q = moves ? "**" + fmt(other) + "**" : fmt(other);
      md << "| " << run << " | " << id << " | " << b << " | " << q << " | " << ratio << " |\n";
      out["metrics"].push_back({{"run", run}, {"metric", id}, {"blade_resolved", value}, {"quasi_steady", other},
                                {"moves", moves}});
    }
  }
  const double wb = blade.value("wall_time_s", 0.0), wq = reduced.value("wall_time_s", 0.0);
  md << "\n" << moved << " metrics move by more than " << 100 * kFidelityMoves << " %.\n\n"
     << "## Cost\n\nWall time of the suite: blade-resolved " << fmt(json(wb), 1) << " s, quasi-steady "
     << fmt(json(wq), 1) << " s (" << (wq > 0 ? fmt(json(wb / wq), 1) : std::string("-")) << "x), same machine and "
     << "thread count, one after the other.\n";
  for (const auto* doc : {&blade, &reduced})
    if (doc->contains("failed_runs") && !(*doc)["failed_runs"].empty())
      md << "\nFailed runs (" << (doc == &blade ? "blade-resolved" : "quasi-steady") << "): "
         << (*doc)["failed_runs"].dump() << "\n";
  out["verdicts_changed"] = changed;
  out["metrics_moved"] = moved;
  out["wall_time_s"] = {{"blade_resolved", wb}, {"quasi_steady", wq}};
  std::filesystem::create_directories(out_dir);
  io::write_json(out_dir / "fidelity.json", out);
  io::write_file_atomically(out_dir / "fidelity.md", md.str());
  return changed;
}

}  // namespace hongsim
