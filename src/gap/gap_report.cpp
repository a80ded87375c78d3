#include "gap/gap_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "gap/channels.h"
#include "io/atomic_file.h"
#include "io/plot.h"

namespace hongsim::gap {
namespace {

std::string num(double v, int precision = 4) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string verdict_line(const nlohmann::json& j) {
  const std::string v = j["verdict"];
  std::ostringstream os;
  if (v == "named") {
    os << "**Named:** ";
    bool first = true;
    for (const auto& e : j["named_effects"]) {
      os << (first ? "" : "; ") << "`" << e["name"].get<std::string>() << "`";
      for (const auto& [k, val] : e["parameters"].items())
        os << " " << k << " = " << num(val.get<double>()) << " +- " << num(e["uncertainty"][k].get<double>(), 2);
      os << " (confidence " << num(e["confidence"].get<double>(), 2) << ")";
      first = false;
    }
    os << ". Held-out gap shrink " << num(100 * j["shrink"].get<double>(), 3) << " %.";
  } else if (v == "none") {
    os << "**No missing effect found:** the residual is within the model's own noise floor (p = "
       << num(j["statistics"]["p_before"].get<double>(), 3) << ").";
  } else {
    os << "**Residual not explained by the library:** the best fit still leaves a significant, structured residual "
       << "(mean square " << num(j["statistics"]["ms_over_floor_after_fit"].get<double>(), 3) << " x the floor, p = "
       << num(j["statistics"]["p_after_fit"].get<double>(), 3) << ").";
  }
  return os.str();
}

void plots(const ReportInputs& in) {
  const auto& ch = in.channel_info;
  // Measured vs model before/after, the three most significant channels.
  std::vector<io::PlotSpec> panels;
  for (std::size_t i = 0; i < in.channels.size() && i < 3; ++i) {
    const int c = in.channels[i];
    io::PlotSpec p;
    p.title = ch[c].name + " (held-out data)";
    p.xlabel = "t (s)";
    p.ylabel = ch[c].unit;
    p.width = 900;
    p.height = 300;
    auto series = [&](const Eigen::MatrixXd& m, const std::string& label) {
      io::Series s{label, in.test_grid, std::vector<double>(m.rows()), "lines"};
      for (Eigen::Index r = 0; r < m.rows(); ++r) s.y[r] = m(r, c);
      return s;
    };
    p.series = {series(in.measured, "measured"), series(in.before, "model before"), series(in.after, "model after")};
    panels.push_back(p);
  }
  if (!panels.empty())
    io::plot_grid_png(in.out_dir / "fit.png", panels, static_cast<int>(panels.size()), 1, "measured vs model, before and after the fit");
  // The residual against the regressor that localises it.
  if (!in.localised.empty()) {
    const LocalisedChannel& l = in.localised.front();
    io::PlotSpec p;
    p.title = "residual of " + l.channel + " against " + l.regressor + " (where it grows: eta^2 " + num(l.eta2, 2) + ")";
    p.xlabel = l.regressor + " (" + l.unit + ")";
    p.ylabel = "residual / floor";
    p.series = {{"residual", l.regressor_values, l.residual, "points"}};
    io::plot_png(in.out_dir / "localise.png", p);
  }
  // The ranking.
  io::PlotSpec p;
  p.title = "ranking: share of the residual each entry explains alone, and its bootstrap confidence";
  p.xlabel = "rank";
  p.ylabel = "share / probability";
  p.yrange = std::make_pair(-0.05, 1.05);
  io::Series conf{"confidence", {}, {}, "linespoints"};
  for (std::size_t i = 0; i < in.ranked.size(); ++i) {
    const auto& e = in.ranked[i];
    p.series.push_back({e.name + (e.selected ? " (named)" : ""), {double(i + 1)}, {e.score}, "points"});
    conf.x.push_back(i + 1);
    conf.y.push_back(e.confidence);
  }
  p.series.push_back(conf);
  io::plot_png(in.out_dir / "ranking.png", p);
}

}  // namespace

void write_gap_report(const ReportInputs& in) {
  if (in.plots) plots(in);
  const nlohmann::json& j = in.json;
  std::ostringstream md;
  md << "# hongsim gap\n\n" << verdict_line(j) << "\n\n";
  md << "Measured: `" << j["inputs"]["measured"].get<std::string>() << "`, scenario `" << j["inputs"]["scenario"].get<std::string>()
     << "`, held out: " << j["holdout"].get<std::string>() << ". Wall time " << num(j["wall_s"].get<double>(), 3) << " s, "
     << j["replays"].get<int>() << " replays. Overlay: `" << j["overlay"].get<std::string>() << "`.\n\n";
  md << "## 1. Compare (output error, closed loop)\n\n";
  md << "Noise floor per channel: the rms of the difference of two replays of the nominal model with different "
        "noise seeds (so the residual's mean square is 1 where the model is right). Overall: mean square "
     << num(j["statistics"]["ms_over_floor_before"].get<double>(), 3) << " x floor over "
     << num(j["statistics"]["effective_samples"].get<double>(), 3) << " effective samples ("
     << num(j["statistics"]["effective_channels"].get<double>(), 3) << " effective channels), p = "
     << num(j["statistics"]["p_before"].get<double>(), 3) << ".\n\n";
  md << "| channel | floor rms | residual rms | ms / floor | n_eff | p | Ljung-Box p |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : j["channels"])
    md << "| " << c["name"].get<std::string>() << (c["significant"].get<bool>() ? " **" : "") << " | "
       << num(c["floor_rms"].get<double>(), 3) << " " << c["unit"].get<std::string>() << " | " << num(c["rms"].get<double>(), 3)
       << " | " << num(c["ms_over_floor"].get<double>(), 3) << " | " << num(c["n_eff"].get<double>(), 3) << " | "
       << num(c["p"].get<double>(), 2) << " | " << num(c["ljung_box"]["p"].get<double>(), 2) << " |\n";
  md << "\n(** significant at alpha / channels.)\n\n## 2. Localise\n\n";
  if (j["localisation"].empty()) md << "No channel is significant.\n\n";
  for (const auto& l : j["localisation"]) {
    md << "- `" << l["channel"].get<std::string>() << "` grows with **" << l["regime"].get<std::string>() << "** (eta^2 "
       << num(l["eta2"].get<double>(), 2) << "; squared growth per quintile bin over its mean:";
    for (const auto& b : l["bins"])
      md << " [" << num(b["from"].get<double>(), 3) << ", " << num(b["to"].get<double>(), 3) << "] "
         << num(b["growth_ms_over_mean"].get<double>(), 3) << ";";
    md << "); its level follows " << l["level_regime"].get<std::string>() << " (eta^2 " << num(l["level_eta2"].get<double>(), 2)
       << "); grows most at:";
    for (const auto& g : l["growth_regimes"]) {
      const nlohmann::json* peak = nullptr;
      for (const auto& b : g["bins"])
        if (!peak || b["growth_ms_over_mean"].get<double>() > (*peak)["growth_ms_over_mean"].get<double>()) peak = &b;
      if (peak)
        md << " " << g["regime"].get<std::string>() << " " << num((*peak)["from"].get<double>(), 3) << "-"
           << num((*peak)["to"].get<double>(), 3) << " " << g["unit"].get<std::string>() << ";";
    }
    md << " windows:";
    if (l["windows_s"].empty()) md << " none";
    for (const auto& w : l["windows_s"]) md << " " << num(w[0].get<double>(), 3) << "-" << num(w[1].get<double>(), 3) << " s";
    md << "\n";
  }
  md << "\n## 3. Name\n\nForward stepwise regression on the library's sensitivities; partial F and BIC counted in "
        "effective samples; confidence = inclusion probability over a moving-block bootstrap.\n\n";
  md << "| rank | entry | explains alone | confidence | named |\n|---|---|---|---|---|\n";
  int rank = 1;
  for (const auto& e : j["ranking"])
    md << "| " << rank++ << " | " << e["name"].get<std::string>() << " | " << num(e["score"].get<double>(), 3) << " | "
       << num(e["confidence"].get<double>(), 2) << " | " << (e["selected"].get<bool>() ? "yes" : "") << " |\n";
  md << "\n";
  for (const auto& s : j["separating_experiments"])
    md << "- Indistinguishable here: `" << s["entries"][0].get<std::string>() << "` and `" << s["entries"][1].get<std::string>()
       << "` (canonical correlation " << num(s["collinearity"].get<double>(), 3) << "); separate them with `"
       << (s["experiment"].is_null() ? std::string("(no experiment in the library)") : s["experiment"].get<std::string>())
       << "`: " << s["why"].get<std::string>() << ".\n";
  md << "\n## 4. Add\n\n";
  if (j.contains("fit"))
    md << "Ceres (Levenberg-Marquardt, bounds from the library), " << j["fit"]["iterations"].get<int>() << " iterations, "
       << j["fit"]["replays"].get<int>() << " replays, cost " << num(j["fit"]["cost_start"].get<double>(), 4) << " -> "
       << num(j["fit"]["cost_final"].get<double>(), 4) << " (" << j["fit"]["message"].get<std::string>() << "). "
       << "Mean square after the fit " << num(j["statistics"]["ms_over_floor_after_fit"].get<double>(), 3) << " x floor.\n\n";
  else
    md << "Nothing to fit.\n\n";
  md << "## 5. Shrink (held-out data)\n\nExcess of the mean square over the floor, mean over channels: "
     << num(j["gap_excess_before"].get<double>(), 4) << " before, " << num(j["gap_excess_after"].get<double>(), 4)
     << " after: shrink **" << num(100 * j["shrink"].get<double>(), 3) << " %**.\n\n";
  md << "| channel | ms / floor before | after |\n|---|---|---|\n";
  for (const auto& [k, v] : j["gap_before"].items())
    md << "| " << k << " | " << num(v.get<double>(), 3) << " | " << num(j["gap_after"][k].get<double>(), 3) << " |\n";
  md << "\n| metric | measured | model before | model after |\n|---|---|---|---|\n";
  for (const auto& [k, v] : j["metrics"]["measured"].items()) {
    // A model without a re-flight (equation error alone) has no metrics: "-".
    auto val = [](const nlohmann::json& x) { return x.is_number() ? num(x.get<double>()) : std::string("-"); };
    const std::string& key = k;  // C++17 lambdas cannot capture a structured binding
    auto model = [&](const char* which) { return j["metrics"][which].value(key, nlohmann::json()); };
    md << "| " << k << " | " << val(v) << " | " << val(model("before")) << " | " << val(model("after")) << " |\n";
  }
  if (in.plots) {
    md << "\n![measured vs model](fit.png)\n\n";
    if (!in.localised.empty()) md << "![localisation](localise.png)\n\n";
    md << "![ranking](ranking.png)\n";
  }
  io::write_file_atomically(in.out_dir / "report.md", md.str());
}

}  // namespace hongsim::gap
