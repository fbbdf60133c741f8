// `rampart bench tradeoff` on a small wall within a 45-second budget:
// every knob in the table, the budget kept, the references, the
// deviations consistent with the K beside them, the DLO and the
// characteristics against Rankine's exact K for a smooth wall, the
// resumed run adding nothing it had, and bad options exiting 2.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli_helpers.hpp"

namespace {

using namespace rampart_test;
using Row = std::map<std::string, std::string>;

// RFC 4180 lines (quoted cells may hold commas) into header-keyed rows.
std::vector<Row> read_csv(const fs::path& p) {
  const std::string text = read_text(p);
  std::vector<std::vector<std::string>> lines(1);
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      lines.back().push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      lines.back().push_back(cell);
      cell.clear();
      lines.emplace_back();
    } else {
      cell += c;
    }
  }
  lines.pop_back();  // after the final '\n'
  std::vector<Row> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    Row r;
    for (std::size_t k = 0; k < lines[0].size(); ++k)
      // Header cells carry their unit ("seconds [s]"): rows by bare name.
      r[lines[0][k].substr(0, lines[0][k].find(" ["))] =
          k < lines[l].size() ? lines[l][k] : "";
    rows.push_back(r);
  }
  return rows;
}

double num(const Row& r, const std::string& key) {
  const std::string& v = r.at(key);
  return v.empty() ? NAN : std::stod(v);
}

// A 4-size passive smooth wall of dodecagons with a short travel (about
// 3 s a run), phi given (no biaxial test), a 150-node DLO.
const char* kCase = R"(
[scene]
kind = "wall"
seed = 1
[particles]
shape = "dodecagon"
[wall]
height_particles = 4
travel_dH = 0.08
[dlo]
nodes = 150
time_limit = 20.0
[compare]
phi_source = "value"
phi = 30.0
)";

constexpr double kBudgetMinutes = 0.75;

TEST(Tradeoff, SmallWallWithinItsBudget) {
  const fs::path d = fresh_dir("tradeoff");
  fs::create_directories(d);
  { std::ofstream(d / "wall.toml") << kCase; }
  const std::string args = "bench tradeoff --case " +
                           (d / "wall.toml").string() + " --budget " +
                           std::to_string(kBudgetMinutes) + " --jobs 2 --out " +
                           (d / "out").string();
  const CliRun r = rampart(args);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json s = read_json(d / "out" / "summary.json");
  // The gate starts no run predicted to end past the budget; predictions
  // miss by tens of per cent on a loaded machine, hence the margin.
  EXPECT_LE(s.at("elapsed_seconds").get<double>(), 60.0 * kBudgetMinutes * 1.5)
      << s.dump();
  EXPECT_EQ(s.at("seeds").get<int>(), 2);
  EXPECT_DOUBLE_EQ(s.at("phi_deg").get<double>(), 30.0);
  for (const char* f :
       {"tradeoff.csv", "tradeoff.md", "pareto_dem.png", "pareto_dem.svg",
        "pareto_dlo.pdf", "pareto_characteristics.png"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;

  const std::vector<Row> rows = read_csv(d / "out" / "tradeoff.csv");
  std::set<std::string> knobs;
  std::map<std::string, int> references, bases, finished;
  const double rankine = std::pow(std::tan(M_PI / 4 + M_PI / 12), 2);  // 3
  for (const Row& row : rows) {
    const std::string key = row.at("model") + "/" + row.at("knob");
    knobs.insert(key);
    references[key] += row.at("reference") == "true";
    bases[key] += row.at("base") == "true";
    finished[key] += row.at("status") == "done";
    const std::string& status = row.at("status");
    if (status == "done") {
      EXPECT_GT(num(row, "seconds"), 0.0) << key;
    } else if (status == "not run") {
      EXPECT_TRUE(std::isfinite(num(row, "predicted_seconds"))) << key;
    }
    if (row.at("reference") == "true") {
      EXPECT_EQ(status, "done") << key;
      if (row.at("model") == "dem") {
        EXPECT_EQ(num(row, "dev_K_critical"), 0.0) << key;
      } else {
        EXPECT_EQ(num(row, "dev_K"), 0.0) << key;
      }
    }
    if (status != "done") continue;
    if (row.at("model") == "dem") {
      EXPECT_EQ(row.at("runs"), "2") << key;
      EXPECT_GT(num(row, "K_peak"), 0.0) << key;
      EXPECT_TRUE(row.at("quasi_static") == "true" ||
                  row.at("quasi_static") == "false");
    } else {
      // A smooth passive wall at phi = 30: the DLO's K is an upper bound
      // on Rankine's exact 3 and within 3 % of it at 150+ nodes at any
      // LP tolerance but the coarsest (1e-4, which the table shows off);
      // the characteristics' net is Rankine's zone alone at delta = 0.
      const double K = num(row, "K");
      if (row.at("model") == "dlo" && row.at("setting") != "0.0001") {
        EXPECT_GE(K, rankine * (1 - 1e-6)) << key << " " << row.at("setting");
        EXPECT_LE(K, rankine * 1.03) << key << " " << row.at("setting");
      }
      if (row.at("knob") == "net at the case's delta") {
        EXPECT_NEAR(K, rankine, 1e-6 * rankine) << row.at("setting");
      }
    }
  }
  for (const char* k :
       {"dem/dem.dt", "dem/dem.velocity_iterations",
        "dem/dem.position_iterations", "dem/wall speed (inertial number)",
        "dem/wall.height_particles", "dem/packing.skin", "dem/output.interval",
        "dem/wall.stop", "dem/dem.dt x dem.velocity_iterations",
        "dem/dem.dt x wall speed", "dlo/dlo.nodes", "dlo/dlo.solver",
        "dlo/dlo.tolerance", "dlo/dlo.adaptive (150 nodes)",
        "dlo/dlo.width_from", "characteristics/net at the case's delta",
        "characteristics/net at delta = 2/3 phi"})
    EXPECT_TRUE(knobs.count(k)) << k;
  // Every knob with a finished setting has one reference (those holding
  // the base runs always do), and the case's own value among its
  // settings, but the skin (not applicable here) and the
  // adaptive-against-full pairs at other node counts.
  for (const auto& [k, n] : references) {
    EXPECT_EQ(n, finished.at(k) > 0 ? 1 : 0) << k;
    if (bases.at(k) > 0) {
      EXPECT_EQ(n, 1) << k;
    }
  }
  for (const auto& [k, n] : bases) {
    if (k != "dem/packing.skin" && k.rfind("dlo/dlo.adaptive (", 0) != 0) {
      EXPECT_GE(n, 1) << k;
    }
  }
  EXPECT_EQ(bases.at("dlo/dlo.adaptive (150 nodes)"), 1);
  // The rough-wall net converges: the coarsest net is further from the
  // finest than the default one is.
  double coarse = NAN, own = NAN;
  for (const Row& row : rows)
    if (row.at("knob") == "net at delta = 2/3 phi") {
      if (std::isnan(coarse)) coarse = std::abs(num(row, "dev_K"));
      if (row.at("base") == "true") own = std::abs(num(row, "dev_K"));
    }
  EXPECT_LT(own, coarse);
  // DLO deviations are the plain ratios to the knob's reference.
  std::map<std::string, double> reference_K;
  for (const Row& row : rows)
    if (row.at("model") == "dlo" && row.at("reference") == "true")
      reference_K[row.at("knob")] = num(row, "K");
  for (const Row& row : rows) {
    if (row.at("model") == "dlo" && row.at("status") == "done") {
      EXPECT_NEAR(num(row, "dev_K"),
                  num(row, "K") / reference_K.at(row.at("knob")) - 1, 1e-12);
    }
  }

  // Again with a budget of a few seconds: every run it had is kept (no
  // run record changes), the tables are rewritten.
  std::map<std::string, std::string> records;
  for (const auto& e : fs::directory_iterator(d / "out" / "runs"))
    records[e.path().filename()] = read_text(e.path() / "run.json");
  const CliRun again =
      rampart("bench tradeoff --case " + (d / "wall.toml").string() +
              " --budget 0.05 --jobs 2 --out " + (d / "out").string());
  ASSERT_EQ(again.code, 0) << again.out;
  for (const auto& [name, text] : records)
    EXPECT_EQ(read_text(d / "out" / "runs" / name / "run.json"), text) << name;
}

TEST(Tradeoff, BadOptionsExitTwo) {
  const fs::path d = fresh_dir("tradeoff_bad");
  const CliRun zero = rampart("bench tradeoff --budget 0 --out " + d.string());
  EXPECT_EQ(zero.code, 2) << zero.out;
  EXPECT_NE(zero.out.find("--budget = 0: must be a positive number"),
            std::string::npos)
      << zero.out;
  const CliRun kind =
      rampart("bench tradeoff --set scene.kind=biaxial --out " + d.string());
  EXPECT_EQ(kind.code, 2) << kind.out;
  EXPECT_NE(kind.out.find("scene.kind = \"biaxial\""), std::string::npos)
      << kind.out;
  EXPECT_FALSE(fs::exists(d / "tradeoff.csv"));
  // The full-size default wall's base seeds (hours each) do not fit a
  // minute: refused before any run starts, with the time they need.
  const CliRun tight =
      rampart("bench tradeoff --case " + std::string(RAMPART_SOURCE_DIR) +
              "/cases/wall.toml --budget 1 --out " + (d / "tight").string());
  EXPECT_EQ(tight.code, 2) << tight.out;
  EXPECT_NE(tight.out.find("2 seeds of the base wall and the biaxial test for "
                           "phi_crit) are predicted to take"),
            std::string::npos)
      << tight.out;
  EXPECT_NE(tight.out.find("give --budget"), std::string::npos) << tight.out;
  EXPECT_FALSE(fs::exists(d / "tight" / "runs"));
}

}  // namespace
