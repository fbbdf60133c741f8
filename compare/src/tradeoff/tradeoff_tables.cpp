#include "tradeoff/tradeoff_tables.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/compare/figures/plot.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

std::string cell(double v) { return std::isfinite(v) ? format_number(v) : ""; }

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string with_interval(const MeanInterval& m, int digits) {
  if (m.n == 0) return "–";
  if (!std::isfinite(m.half_width)) return fixed(m.mean, digits);
  return fixed(m.mean, digits) + " ± " + fixed(m.half_width, digits);
}

std::string percent(const MeanInterval& m) {
  if (m.n == 0) return "–";
  std::string s = fixed(100.0 * m.mean, 1);
  if (std::isfinite(m.half_width) && m.half_width > 0)
    s += " ± " + fixed(100.0 * m.half_width, 1);
  return s + " %";
}

MeanInterval ratios_minus_one(const std::vector<double>& a,
                              const std::vector<double>& ref) {
  std::vector<double> d;
  for (std::size_t k = 0; k < std::min(a.size(), ref.size()); ++k)
    if (ref[k] != 0.0) d.push_back(a[k] / ref[k] - 1.0);
  return mean_interval(d);
}

// The error a Pareto figure plots: the largest |deviation| of the row.
double error_of(const TradeoffRow& r) {
  if (r.model != "dem") return std::abs(r.dev_K);
  if (r.dev_K_peak.n == 0) return NAN;
  return std::max(std::abs(r.dev_K_peak.mean), std::abs(r.dev_K_critical.mean));
}

void write_pareto(const std::vector<TradeoffRow>& rows,
                  const std::string& model, const fs::path& dir) {
  struct P {
    double s, e;
    std::string label;
  };
  // A knob's reference deviates by nothing by definition, so it is left
  // out; a run shared by several knobs (the case's own setting, a grid
  // cell on an axis) is drawn once.
  std::vector<P> points;
  for (const TradeoffRow& r : rows) {
    if (r.model != model || r.status != "done" || r.is_reference ||
        !std::isfinite(error_of(r)) || !(r.seconds > 0))
      continue;
    const P q{r.seconds, 100.0 * error_of(r), r.knob + " " + r.setting};
    bool seen = false;
    for (const P& o : points) seen = seen || (o.s == q.s && o.e == q.e);
    if (!seen) points.push_back(q);
  }
  if (points.empty()) return;
  std::sort(points.begin(), points.end(),
            [](const P& a, const P& b) { return a.s < b.s; });
  Plot p;
  p.title = model == "dem"   ? "DEM: deviation from each knob's reference"
            : model == "dlo" ? "DLO: deviation from each knob's reference"
                             : "Characteristics: deviation from the finest net";
  p.legend_left = false;
  p.x_label = "seconds per run (log scale)";
  p.y_label = model == "dem" ? "max |K_peak, K_crit deviation| (%)"
                             : "|K deviation| (%)";
  p.x_log = true;
  PlotSeries all;
  all.label = "settings";
  all.line = false;
  all.marker = Marker::kRing;
  all.colour = {0.45, 0.45, 0.45};
  PlotSeries front;
  front.label = "Pareto front (no setting both faster and closer)";
  front.marker = Marker::kDisc;
  front.colour = {0.8, 0.2, 0.1};
  double best = HUGE_VAL;
  for (const P& q : points) {
    all.x.push_back(q.s);
    all.y.push_back(q.e);
    if (q.e < best) {
      best = q.e;
      front.x.push_back(q.s);
      front.y.push_back(q.e);
      p.points.push_back({q.label, q.s, q.e, front.colour});
    }
  }
  p.series = {all, front};
  write_plot(p, dir / ("pareto_" + model));
}

}  // namespace

std::vector<TradeoffRow> rows_against_reference(
    const std::vector<SettingOutcome>& knob) {
  const SettingOutcome* ref = nullptr;
  for (const SettingOutcome& o : knob)
    if (o.status == "done") ref = &o;
  std::vector<TradeoffRow> rows;
  for (const SettingOutcome& o : knob) {
    TradeoffRow r;
    const Setting& s = o.setting;
    r.model = s.model;
    r.knob = s.knob;
    r.setting = s.value;
    r.status = o.status;
    r.note = s.note;
    r.base = s.base;
    r.predicted_seconds = s.predicted;
    r.seconds = o.seconds;
    r.runs = static_cast<int>(std::max(o.K_critical.size(), o.K.size()));
    r.K_peak = mean_interval(o.K_peak);
    r.K_critical = mean_interval(o.K_critical);
    r.K = o.K.empty() ? NAN : o.K.front();
    r.inertial_number = o.inertial_number;
    if (s.model == "dem" && o.status == "done")
      r.quasi_static = o.quasi_static ? "true" : "false";
    if (ref) {
      r.reference = ref->setting.value;
      r.is_reference = ref == &o;
      if (o.status == "done") {
        r.dev_K_peak = ratios_minus_one(o.K_peak, ref->K_peak);
        r.dev_K_critical = ratios_minus_one(o.K_critical, ref->K_critical);
        if (!o.K.empty() && !ref->K.empty() && ref->K.front() != 0.0)
          r.dev_K = o.K.front() / ref->K.front() - 1.0;
      }
    }
    rows.push_back(r);
  }
  return rows;
}

void write_tradeoff_tables(const std::vector<TradeoffRow>& rows,
                           const fs::path& dir) {
  std::string csv = csv_line(csv_header({"model",
                                         "knob",
                                         "setting",
                                         "base",
                                         "reference",
                                         "status",
                                         "runs",
                                         "seconds",
                                         "predicted_seconds",
                                         "K_peak",
                                         "K_peak_ci95",
                                         "K_critical",
                                         "K_critical_ci95",
                                         "K",
                                         "dev_K_peak",
                                         "dev_K_peak_ci95",
                                         "dev_K_critical",
                                         "dev_K_critical_ci95",
                                         "dev_K",
                                         "inertial_number",
                                         "quasi_static",
                                         "note"}));
  for (const TradeoffRow& r : rows) {
    auto mean = [](const MeanInterval& m) {
      return m.n ? cell(m.mean) : std::string();
    };
    auto hw = [](const MeanInterval& m) {
      return m.n ? cell(m.half_width) : std::string();
    };
    csv += csv_line({r.model,
                     r.knob,
                     r.setting,
                     r.base ? "true" : "false",
                     r.is_reference ? "true" : "false",
                     r.status,
                     std::to_string(r.runs),
                     cell(r.seconds),
                     cell(r.predicted_seconds),
                     mean(r.K_peak),
                     hw(r.K_peak),
                     mean(r.K_critical),
                     hw(r.K_critical),
                     cell(r.K),
                     mean(r.dev_K_peak),
                     hw(r.dev_K_peak),
                     mean(r.dev_K_critical),
                     hw(r.dev_K_critical),
                     cell(r.dev_K),
                     cell(r.inertial_number),
                     r.quasi_static,
                     r.note});
  }
  write_file_atomic(dir / "tradeoff.csv", csv);

  // The same as Markdown, one table per model ("*" the case's own value,
  // "ref" the knob's reference).
  std::string md = "# Speed-accuracy tradeoff\n";
  for (const char* model : {"dem", "dlo", "characteristics"}) {
    const bool dem = std::string(model) == "dem";
    md += std::string("\n## ") + model + "\n\n";
    md += dem ? "| knob | setting | s / run | K_peak | K_crit | dev K_peak | "
                "dev K_crit | I | quasi-static | status |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n"
              : "| knob | setting | s / run | K | dev K | status |\n"
                "|---|---|---|---|---|---|\n";
    for (const TradeoffRow& r : rows) {
      if (r.model != model) continue;
      std::string setting = r.setting;
      if (r.base) setting += " *";
      if (r.is_reference) setting += " (ref)";
      std::string status = r.status;
      if (!r.note.empty() && r.status != "done") status += ": " + r.note;
      if (r.status == "not run" && std::isfinite(r.predicted_seconds))
        status += " (predicted " + fixed(r.predicted_seconds, 0) + " s)";
      const std::string seconds = fixed(r.seconds, r.seconds < 1 ? 3 : 1);
      if (dem) {
        char I[32] = "–";
        if (std::isfinite(r.inertial_number))
          std::snprintf(I, sizeof I, "%.2g", r.inertial_number);
        md += "| " + r.knob + " | " + setting + " | " + seconds + " | " +
              with_interval(r.K_peak, 2) + " | " +
              with_interval(r.K_critical, 2) + " | " + percent(r.dev_K_peak) +
              " | " + percent(r.dev_K_critical) + " | " + I + " | " +
              (r.quasi_static.empty() ? "–" : r.quasi_static) + " | " + status +
              " |\n";
      } else {
        md += "| " + r.knob + " | " + setting + " | " + seconds + " | " +
              fixed(r.K, 4) + " | " +
              (std::isfinite(r.dev_K) ? fixed(100.0 * r.dev_K, 3) + " %"
                                      : std::string("–")) +
              " | " + status + " |\n";
      }
    }
  }
  write_file_atomic(dir / "tradeoff.md", md);
  for (const char* model : {"dem", "dlo", "characteristics"})
    write_pareto(rows, model, dir);
}

}  // namespace rampart::compare
