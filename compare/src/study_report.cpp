#include "study_report.hpp"

#include <algorithm>
#include <cstdlib>

#include "rampart/compare/output.hpp"
#include "rampart/compare/plot.hpp"
#include "rampart/compare/statistics.hpp"

namespace rampart::compare {
namespace {

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  return v;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '&')
      out += "&amp;";
    else
      out += ch;
  }
  return out;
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

nlohmann::json write_study_report(
    const Study& study,
    const std::vector<std::map<std::string, std::string>>& fields,
    const std::string& status_line, const std::filesystem::path& out) {
  const int seed = axis_index(study, "scene.seed");
  std::vector<int> others;  // every axis but the seed
  for (int a = 0; a < static_cast<int>(study.axes.size()); ++a)
    if (a != seed) others.push_back(a);

  // Means over the seed axis.
  std::string csv;
  for (int a : others) csv += study.axes[a].key + ",";
  csv += "field,n,mean,ci95_low,ci95_high,sd\n";
  std::string table;
  if (!study.report.y.empty()) {
    table = "<h2>Means over the seeds</h2>\n<table><tr>";
    for (int a : others) table += "<th>" + escape(study.axes[a].key) + "</th>";
    for (const std::string& y : study.report.y)
      table += "<th>" + escape(y) + " (n; 95 % interval)</th>";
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
        table += "<td>" + escape(study.cases[members[0]].values[a]) + "</td>";
      for (const std::string& y : study.report.y) {
        std::vector<double> v;
        for (std::size_t k : members) {
          const auto it = fields[k].find(y);
          if (it == fields[k].end()) continue;
          if (const auto n = number(it->second)) v.push_back(*n);
        }
        const MeanInterval m = mean_interval(v);
        for (int a : others) csv += study.cases[members[0]].values[a] + ",";
        csv += y + "," + std::to_string(m.n) + "," + format_number(m.mean) +
               "," + format_number(m.low()) + "," + format_number(m.high()) +
               "," + format_number(m.sd) + "\n";
        char cell[96];
        if (m.n == 0)
          std::snprintf(cell, sizeof cell, "–");
        else if (m.n == 1)
          std::snprintf(cell, sizeof cell, "%.4g (1)", m.mean);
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
  static const Colour palette[] = {{0.12, 0.47, 0.71}, {0.85, 0.37, 0.01},
                                   {0.11, 0.62, 0.47}, {0.46, 0.44, 0.70},
                                   {0.91, 0.16, 0.54}, {0.40, 0.65, 0.12}};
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
        s.colour = palette[colour++ % 6];
        for (const auto& [xv, ys] : points)
          for (std::size_t r = 0; r < (x_axis >= 0 ? 1 : ys.size()); ++r) {
            const MeanInterval m =
                x_axis >= 0 ? mean_interval(ys) : mean_interval({ys[r]});
            s.x.push_back(xv);
            s.y.push_back(m.mean);
            s.y_low.push_back(m.low());
            s.y_high.push_back(m.high());
          }
        plot.series.push_back(std::move(s));
      }
      std::string stem =
          "study_" + y + (study.report.x.size() > 1 ? "_vs_" + x : "");
      std::replace(stem.begin(), stem.end(), '.', '_');
      write_plot(plot, out / stem);
      figures.push_back(stem + ".png");
      const std::string svg = plot_svg(plot);
      svgs += svg.substr(std::min(svg.size(), svg.find("<svg"))) + "\n";
    }

  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>rampart study</title><style>body{font-family:sans-serif;"
      "max-width:60rem;margin:1.5rem auto;padding:0 1rem}svg{max-width:100%;"
      "height:auto}table{border-collapse:collapse;font-size:0.9rem}td,th{"
      "border:1px solid #bbb;padding:0.2rem 0.5rem}</style></head><body>\n"
      "<h1>Study " +
      escape(study.file.filename().string()) + "</h1>\n<p>" +
      escape(status_line) +
      " Tables: study.csv (every run), study_means.csv.</p>\n" + svgs + table +
      "</body></html>\n";
  write_file_atomic(out / "study_report.html", html);
  return figures;
}

}  // namespace rampart::compare
