#include "gap/metrics_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "io/atomic_file.h"
#include "io/plot.h"

namespace hongsim::gap {
namespace {

std::string fmt(const nlohmann::json& v, int precision = 4) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) return "-";
  std::ostringstream os;
  os << std::setprecision(precision) << v.get<double>();
  return os.str();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string report_md(const nlohmann::json& g) {
  std::ostringstream md;
  md << "# hongsim gap --metrics: " << g["name"].get<std::string>() << "\n\n**Verdict: " << g["verdict"].get<std::string>() << "**";
  for (const auto& ne : g["named"]) {
    md << " — " << ne["name"].get<std::string>() << ":";
    for (const auto& p : ne["parameters"])
      md << " " << p["key"].get<std::string>() << " = " << fmt(p["value"]) << " ± " << fmt(p["sigma"], 2)
         << (p["at_range_bound"].get<bool>() ? " (at its range's bound)" : "");
    md << " (Akaike weight " << fmt(ne["confidence"], 2) << ")";
  }
  const auto& c = g["compare"];
  const auto& r = g["remainder"];
  const auto& h = g["holdout"];
  md << "\n\nFit metrics: chi-square " << fmt(c["chi2"]) << " on " << c["dof"] << " (p = " << fmt(c["p"], 3) << ")";
  if (!g["named"].empty()) md << " -> " << fmt(r["chi2"]) << " on " << r["dof"] << " (p = " << fmt(r["p"], 3) << ")";
  md << ". Held out: ";
  if (h["metrics"].get<int>() > 0)
    md << h["metrics"] << " metric(s), chi-square " << fmt(h["chi2_before"]) << " -> " << fmt(h["chi2_after"]) << ", excess shrink "
       << fmt(100 * h["shrink"].get<double>(), 3) << " %" << (h["agrees_after"].get<bool>() ? ", agreeing after" : ", still disagreeing after")
       << ".\n\n";
  else
    md << "none (no shrink can be shown).\n\n";
  md << "| metric | held out | measured | simulated before | z | simulated after | z | computed as | source |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : g["metrics"])
    md << "| " << m["id"].get<std::string>() << " | " << (m["holdout"].get<bool>() ? "yes" : "") << " | " << fmt(m["value"]) << " ± "
       << fmt(m["sigma"], 2) << " " << m["unit"].get<std::string>() << " | " << fmt(m["before"]["simulated"]) << " | "
       << fmt(m["before"]["z"], 3) << " | " << fmt(m["after"]["simulated"]) << " | " << fmt(m["after"]["z"], 3) << " | "
       << m["computed_as"].get<std::string>() << " | " << m["source"].get<std::string>() << " |\n";
  int step = 0;
  for (const auto& s : g["steps"]) {
    md << "\n## Step " << ++step << ": chi-square " << fmt(s["chi2_before"]) << " before; named: "
       << (s["named"].is_null() ? std::string("nothing significant") : s["named"].get<std::string>()) << "\n\n"
       << "| entry | scan best chi2 | fitted chi2 | drop | p | values | Akaike weight |\n|---|---|---|---|---|---|---|\n";
    for (const auto& e : s["candidates"]) {
      std::string values;
      if (e.contains("values"))
        for (std::size_t k = 0; k < e["values"].size(); ++k) values += (k ? ", " : "") + fmt(e["values"][k]) + " ± " + fmt(e["sigma"][k], 2);
      md << "| " << e["entry"].get<std::string>() << " | " << fmt(e["chi2_scan"]) << " | " << fmt(e.value("chi2", nlohmann::json()))
         << " | " << fmt(e.value("drop", nlohmann::json())) << " | " << fmt(e.value("p", nlohmann::json()), 3) << " | " << values << " | "
         << fmt(e["weight"], 2) << " |\n";
    }
    // A scan point the simulator could not evaluate is a finding in itself (a model that
    // cannot hold a value in its range), and it changes where the fit starts: listed.
    std::string failed;
    int n_failed = 0;
    for (const auto& e : s["candidates"])
      for (const auto& pt : e["scan"])
        if (pt.contains("error") && pt["error"].is_string() && !pt["error"].get<std::string>().empty() && n_failed++ < 5)
          failed += "\n- " + e["entry"].get<std::string>() + " at " + fmt(pt["value"]) + ": " + pt["error"].get<std::string>();
    if (n_failed) md << "\n" << n_failed << " scan point(s) failed:" << failed << (n_failed > 5 ? "\n- ..." : "") << "\n";
    if (!s["too_many_parameters"].empty()) {
      md << "\nNot tried (more parameters than the fit metrics leave degrees of freedom for):";
      for (const auto& n : s["too_many_parameters"]) md << " " << n.get<std::string>();
      md << "\n";
    }
  }
  if (!g["not_applicable"].empty()) {
    md << "\nNot acting on these metrics' models:";
    for (const auto& n : g["not_applicable"]) md << " " << n.get<std::string>();
    md << "\n";
  }
  md << "\n" << g["evaluations"] << " evaluations, " << fmt(g["wall_s"], 3) << " s.\n";
  return md.str();
}

std::string metrics_csv(const nlohmann::json& g) {
  std::ostringstream csv;
  csv << "id,holdout,unit,measured,sigma,simulated_before,z_before,simulated_after,z_after,computed_as,source\n" << std::setprecision(9);
  for (const auto& m : g["metrics"])
    csv << csv_field(m["id"].get<std::string>()) << "," << (m["holdout"].get<bool>() ? 1 : 0) << "," << csv_field(m["unit"].get<std::string>())
        << "," << m["value"].get<double>() << "," << m["sigma"].get<double>() << "," << m["before"]["simulated"].get<double>() << ","
        << m["before"]["z"].get<double>() << "," << m["after"]["simulated"].get<double>() << "," << m["after"]["z"].get<double>() << ","
        << csv_field(m["computed_as"].get<std::string>()) << "," << csv_field(m["source"].get<std::string>()) << "\n";
  return csv.str();
}

void plot_metrics(const std::filesystem::path& png, const nlohmann::json& g) {
  io::PlotSpec p;
  p.title = g["name"].get<std::string>() + ": measured - simulated, in sigmas";
  p.xlabel = "metric (file order; held-out ones marked)";
  p.ylabel = "z";
  io::Series before{"nominal model", {}, {}, "points"}, after{"with the named effects", {}, {}, "points"}, held{"held out", {}, {}, "points"};
  const double n = static_cast<double>(g["metrics"].size());
  double x = 0;
  for (const auto& m : g["metrics"]) {
    ++x;
    before.x.push_back(x);
    before.y.push_back(m["before"]["z"].get<double>());
    after.x.push_back(x + 0.15);
    after.y.push_back(m["after"]["z"].get<double>());
    if (m["holdout"].get<bool>()) {
      held.x.push_back(x);
      held.y.push_back(0);
    }
  }
  p.series = {before, after};
  if (!held.x.empty()) p.series.push_back(held);
  p.series.push_back({"+-2 sigma", {0.5, n + 0.5, NAN, 0.5, n + 0.5}, {2, 2, NAN, -2, -2}, "lines"});
  p.xrange = std::make_pair(0.5, n + 0.5);
  io::plot_png(png, p);
}

void plot_scan(const std::filesystem::path& png, const nlohmann::json& g) {
  if (g["steps"].empty()) return;
  io::PlotSpec scan;
  scan.title = "step 1: fit metrics' chi-square across each entry's physical range";
  scan.xlabel = "position in the entry's range (0 = low end, 1 = high end)";
  scan.ylabel = "chi-square";
  scan.logy = true;
  for (const auto& c : g["steps"][0]["candidates"]) {
    if (!c.contains("range")) continue;  // a vector entry: secants, no scan
    const double lo = c["range"][0], hi = c["range"][1];
    io::Series s{c["entry"].get<std::string>(), {}, {}, "linespoints"};
    for (const auto& pt : c["scan"])
      if (pt["chi2"].is_number()) {
        s.x.push_back((pt["value"].get<double>() - lo) / (hi - lo));
        s.y.push_back(std::max(pt["chi2"].get<double>(), 1e-3));
      }
    if (!s.x.empty()) scan.series.push_back(s);
  }
  if (!scan.series.empty()) io::plot_png(png, scan);
}

}  // namespace

void write_metrics_report(const std::filesystem::path& out_dir, const nlohmann::json& gap, bool plots) {
  io::write_file_atomically(out_dir / "metrics.csv", metrics_csv(gap));
  io::write_file_atomically(out_dir / "report.md", report_md(gap));
  if (!plots) return;
  plot_metrics(out_dir / "metrics.png", gap);
  plot_scan(out_dir / "scan.png", gap);
}

}  // namespace hongsim::gap
