#include "study/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "figures/html_text.hpp"
#include "figures/inline_svg.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/statistics.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/compare/figures/plot.hpp"

namespace rampart::compare {
namespace {

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  return v;
}

// The colour of a report figure's k-th line or series.
Colour line_colour(int k) {
  static const Colour palette[] = {{0.12, 0.47, 0.71}, {0.85, 0.37, 0.01},
                                   {0.11, 0.62, 0.47}, {0.46, 0.44, 0.70},
                                   {0.91, 0.16, 0.54}, {0.40, 0.65, 0.12}};
  return palette[k % 6];
}

int axis_index(const Study& s, const std::string& key) {
  for (std::size_t a = 0; a < s.axes.size(); ++a)
    if (s.axes[a].key == key) return static_cast<int>(a);
  return -1;
}

// "key = value, ..." over the axes in `which`.
std::string label_of(const Study& s, const StudyCase& c,
                     const std::vector<int>& which) {
  std::string out;
  for (int a : which)
    out += (out.empty() ? "" : ", ") + s.axes[a].key + " = " + c.values[a];
  return out;
}

}  // namespace

nlohmann::json write_study_report(const Study& study, const Fields& fields,
                                  const std::string& status_line,
                                  const std::vector<NamedPlot>& extra,
                                  const std::filesystem::path& out) {
  const int seed = axis_index(study, "scene.seed");
  std::vector<int> others;  // every axis but the seed
  for (int a = 0; a < static_cast<int>(study.axes.size()); ++a)
    if (a != seed) others.push_back(a);

  // Means over the seed axis.
  // Each row's mean, interval and sd are in the unit of its field, which
  // the row's `unit` cell gives.
  std::string csv;
  const UnitLookup axis_unit = [](std::string_view key) {
    const FieldSpec* f = find_field(key);
    return std::optional<std::string>(f ? output_unit_of(*f) : "-");
  };
  for (int a : others)
    csv += csv_header({study.axes[a].key}, axis_unit).front() + ",";
  csv += "field,unit,n [count],mean,ci95_low,ci95_high,sd\n";
  std::string table;
  if (!study.report.y.empty()) {
    table = "<h2>Means over the seeds</h2>\n<table><tr>";
    for (int a : others)
      table += "<th>" + html_escape(study.axes[a].key) + "</th>";
    for (const std::string& y : study.report.y)
      table += "<th>" + html_escape(y) + " (n; 95 % interval)</th>";
    table += "</tr>\n";
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < study.cases.size(); ++k) {
      std::string key;
      for (int a : others) key += study.cases[k].values[a] + "\x1f";
      if (!groups.count(key)) order.push_back(key);
      groups[key].push_back(k);
    }
    for (const std::string& key : order) {
      const std::vector<std::size_t>& members = groups[key];
      table += "<tr>";
      for (int a : others)
        table +=
            "<td>" + html_escape(study.cases[members[0]].values[a]) + "</td>";
      for (const std::string& y : study.report.y) {
        std::vector<double> v;
        for (std::size_t k : members) {
          const auto it = fields[k].find(y);
          if (it == fields[k].end()) continue;
          if (const auto n = number(it->second)) v.push_back(*n);
        }
        const MeanInterval m = mean_interval(v);
        for (int a : others) csv += study.cases[members[0]].values[a] + ",";
        const std::string last = y.substr(y.rfind('.') + 1);
        csv += y + "," + output_unit(last).value_or("") + "," +
               std::to_string(m.n) + "," + format_number(m.mean) + "," +
               format_number(m.low()) + "," + format_number(m.high()) + "," +
               format_number(m.sd) + "\n";
        char cell[96];
        if (m.n == 0)
          std::snprintf(cell, sizeof cell, "–");
        else if (m.n == 1)
          std::snprintf(cell, sizeof cell, "%.4g (1)", m.mean);
        else if (!m.shown())
          std::snprintf(cell, sizeof cell, "%.4g (%d; range %.4g – %.4g)",
                        m.mean, m.n, m.min, m.max);
        else
          std::snprintf(cell, sizeof cell, "%.4g (%d; %.4g – %.4g)", m.mean,
                        m.n, m.low(), m.high());
        table += std::string("<td>") + cell + "</td>";
      }
      table += "</tr>\n";
    }
    table += "</table>\n";
  }
  write_file_atomic(out / "study_means.csv", csv);

  // Figures: against an axis (means over the seeds, one line per
  // combination of the other axes) or against a summary field (one point
  // per run, one series per value of the group axis).
  nlohmann::json figures = nlohmann::json::array();
  std::string svgs;
  const int group = axis_index(study, study.report.group);
  for (const std::string& x : study.report.x)
    for (const std::string& y : study.report.y) {
      const int x_axis = axis_index(study, x);
      std::vector<int> line_axes;
      if (x_axis >= 0) {
        for (int a : others)
          if (a != x_axis) line_axes.push_back(a);
      } else if (group >= 0) {
        line_axes.push_back(group);
      }
      std::map<std::string, std::map<double, std::vector<double>>> lines;
      for (std::size_t k = 0; k < study.cases.size(); ++k) {
        const auto yi = fields[k].find(y);
        if (yi == fields[k].end()) continue;
        std::optional<double> xv;
        if (x_axis >= 0) {
          xv = number(study.cases[k].values[x_axis]);
        } else if (const auto xi = fields[k].find(x); xi != fields[k].end()) {
          xv = number(xi->second);
        }
        const auto yv = number(yi->second);
        if (!xv || !yv) continue;
        lines[label_of(study, study.cases[k], line_axes)][*xv].push_back(*yv);
      }
      Plot plot;
      plot.title = y + " against " + x;
      plot.x_label = x;
      plot.y_label = y;
      plot.y_from_zero = false;
      int colour = 0;
      for (const auto& [key, points] : lines) {
        PlotSeries s;
        s.label = key.empty() ? y : key;
        s.marker = Marker::kDisc;
        s.line = x_axis >= 0;
        s.colour = line_colour(colour++);
        for (const auto& [xv, ys] : points)
          for (std::size_t r = 0; r < (x_axis >= 0 ? 1 : ys.size()); ++r) {
            const MeanInterval m =
                x_axis >= 0 ? mean_interval(ys) : mean_interval({ys[r]});
            s.x.push_back(xv);
            s.y.push_back(m.mean);
            s.y_low.push_back(m.band_low());
            s.y_high.push_back(m.band_high());
          }
        plot.series.push_back(std::move(s));
      }
      std::string stem =
          "study_" + y + (study.report.x.size() > 1 ? "_vs_" + x : "");
      std::replace(stem.begin(), stem.end(), '.', '_');
      write_plot(plot, out / stem);
      figures.push_back(stem + ".png");
      svgs +=
          inline_svg(plot_svg(plot), "fig" + std::to_string(figures.size())) +
          "\n";
    }

  for (const NamedPlot& p : extra) {
    write_plot(p.plot, out / p.stem);
    figures.push_back(p.stem + ".png");
    svgs +=
        inline_svg(plot_svg(p.plot), "fig" + std::to_string(figures.size())) +
        "\n";
  }
  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>rampart study</title><style>body{font-family:sans-serif;"
      "max-width:60rem;margin:1.5rem auto;padding:0 1rem}svg{max-width:100%;"
      "height:auto}table{border-collapse:collapse;font-size:0.9rem}td,th{"
      "border:1px solid #bbb;padding:0.2rem 0.5rem}</style></head><body>\n"
      "<h1>Study " +
      html_escape(study.file.filename().string()) + "</h1>\n<p>" +
      html_escape(status_line) +
      " Tables: study.csv (every run), study_means.csv.</p>\n" + svgs + table +
      "</body></html>\n";
  write_file_atomic(out / "study_report.html", html);
  return figures;
}

std::vector<NamedPlot> small_strain_fit_plots(const Study& study,
                                              const Fields& fields,
                                              const nlohmann::json& fits) {
  // Per confining pressure: (e, Mn, G0) of each run with a G0.
  struct Point {
    double e, mn, g0;
  };
  std::map<double, std::vector<Point>> by_pressure;
  for (std::size_t k = 0; k < study.cases.size(); ++k) {
    auto get = [&](const char* name) -> std::optional<double> {
      const auto it = fields[k].find(name);
      return it == fields[k].end() ? std::nullopt : number(it->second);
    };
    const auto g0 = get("G0"), e = get("void_ratio_initial"),
               mn = get("coordination_initial");
    if (!g0 || !(*g0 > 0) || !e || !mn) continue;
    by_pressure[study.cases[k].resolved.get_double(
                    "biaxial.confining_pressure")]
        .push_back({*e, *mn, *g0});
  }
  if (by_pressure.empty()) return {};
  auto fit_value = [&](const char* eq, const char* p) {
    return fits.at(eq).at("parameters").at(p).at("value").get<double>();
  };
  auto converged = [&](const char* eq) {
    return fits.contains(eq) && fits[eq].value("status", "") == "converged";
  };
  std::vector<NamedPlot> out;
  for (bool by_void : {true, false}) {
    const char* eq = by_void ? "eq_6_12" : "eq_6_11";
    Plot plot;
    plot.title = by_void ? "G0 against void ratio, eq 6.12 fit"
                         : "G0 against coordination number, eq 6.11 fit";
    plot.x_label = by_void ? "initial void ratio e" : "initial coordination Mn";
    plot.y_label = "G0 (Pa)";
    int colour = 0;
    for (const auto& [sigma, points] : by_pressure) {
      const Colour c = line_colour(colour++);
      PlotSeries s;
      s.label = "sigma0 = " + format_number(sigma) + " Pa";
      s.line = false;
      s.marker = Marker::kDisc;
      s.colour = c;
      double lo = 1e300, hi = -1e300;
      for (const Point& q : points) {
        const double x = by_void ? q.e : q.mn;
        s.x.push_back(x);
        s.y.push_back(q.g0);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      plot.series.push_back(std::move(s));
      if (!converged(eq) || !(hi > lo)) continue;
      PlotSeries curve;
      curve.colour = c;
      for (int i = 0; i <= 40; ++i) {
        const double x = lo + (hi - lo) * i / 40.0;
        double g = NAN;
        if (by_void) {
          const double a = fit_value(eq, "a");
          g = fit_value(eq, "A") * (a - x) * (a - x) / (1 + x) *
              std::pow(sigma, fit_value(eq, "n"));
        } else if (x > fit_value(eq, "M0")) {
          g = fit_value(eq, "alpha") *
              std::pow(x - fit_value(eq, "M0"), fit_value(eq, "m")) *
              std::pow(sigma, fit_value(eq, "r"));
        }
        curve.x.push_back(x);
        curve.y.push_back(g);
      }
      plot.series.push_back(std::move(curve));
    }
    out.push_back({by_void ? "study_G0_eq_6_12" : "study_G0_eq_6_11", plot});
  }
  return out;
}

}  // namespace rampart::compare
