// `--dry-run` on every command that computes, and the output folder
// checked before anything runs (label `extremes`; validation only, no
// scene is ever run here). A dry run makes every check a run makes,
// prints the plan and exits 0, or exits 2 naming the field, and creates
// nothing: no output folder, no error.json. An unusable --out stops a run
// (and a dry run) with exit 2 before anything is computed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "../compare/cli_helpers.hpp"

using namespace rampart_test;
using nlohmann::json;

namespace {

const std::string kCases = std::string(RAMPART_SOURCE_DIR) + "/cases/";

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// A small tessellation from `rampart pack` (a packing, not a scene run),
// for `dlo blocks --packing`.
const fs::path& small_packing() {
  static const fs::path p = [] {
    const fs::path d = fresh_dir("dry_run_packing_for_blocks");
    const CliRun r =
        rampart("pack --domain 6 4 --count 60 --out " + d.string());
    EXPECT_EQ(r.code, 0) << r.out;
    return d / "packing.json";
  }();
  return p;
}

// A study of two quick wall cases; `values` is the axis' TOML array.
fs::path wall_study(const std::string& name, const std::string& values) {
  const fs::path d = fresh_dir("dry_run_study_" + name);
  fs::create_directories(d);
  write_text(d / "study.toml", "[study]\nbase = \"" + kCases +
                                   "wall.toml\"\n[[axis]]\nkey = "
                                   "\"wall.friction\"\nvalues = " +
                                   values + "\n");
  return d / "study.toml";
}

struct Command {
  std::string name;     // as the plan names it
  std::string args;     // a valid quick invocation, without --out
  std::string invalid;  // the same with one refused value
  std::string field;    // what the refusal names
};

std::vector<Command> commands() {
  const std::string dlo_wall =
      "dlo wall --phi 30 --delta 10 --height 1 --condition A --mode passive";
  return {
      {"run", "run " + kCases + "wall.toml",
       "run " + kCases + "wall.toml --set wall.velocity=-1", "wall.velocity"},
      {"compare", "compare --case " + kCases + "compare.toml",
       "compare --case " + kCases + "compare.toml --set compare.seeds=0",
       "compare.seeds"},
      {"sweep", "sweep " + wall_study("ok", "[0.0, 0.3]").string(),
       "sweep " + wall_study("bad", "[0.0, 2.0]").string(), "wall.friction"},
      {"bench tradeoff", "bench tradeoff --case " + kCases + "compare.toml",
       "bench tradeoff --case " + kCases + "compare.toml --budget -1",
       "--budget"},
      {"pack", "pack --domain 30 20 --count 300",
       "pack --domain 30 20 --count 0", "--count"},
      {"dem wall", "dem wall --case " + kCases + "wall.toml",
       "dem wall --case " + kCases + "wall.toml --set dem.dt=0", "dem.dt"},
      {"dem biaxial", "dem biaxial --case " + kCases + "biaxial.toml",
       "dem biaxial --case " + kCases +
           "biaxial.toml --set biaxial.servo_gain=0",
       "biaxial.servo_gain"},
      {"dlo wall", dlo_wall + " --nodes 300", dlo_wall + " --nodes 2",
       "--nodes"},
      {"dlo blocks",
       "dlo blocks --packing " + small_packing().string() + " --condition A",
       "dlo blocks --packing " + small_packing().string() +
           " --condition A --mu -1",
       "--mu"},
      {"dlo footing", "dlo footing --nodes 300", "dlo footing --nodes 2",
       "--nodes"},
  };
}

// The command's name as a folder name ("dem wall" -> "dem_wall").
std::string folder_name(std::string name) {
  for (char& ch : name)
    if (ch == ' ') ch = '_';
  return name;
}

bool has_progress_line(const std::string& out) {
  return out.find(" %  ") != std::string::npos ||
         out.find("ms/step") != std::string::npos;
}

}  // namespace

// Valid: exit 0, the plan (checks, output folder, cost) on stderr, nothing
// created; with --json the plan as JSON on stdout.
TEST(DryRun, EveryComputingCommandPlansAndCreatesNothing) {
  for (const Command& c : commands()) {
    const fs::path out = fresh_dir("dry_run_" + folder_name(c.name)) / "deeper";
    const CliRun r = rampart(c.args + " --out " + out.string() + " --dry-run");
    EXPECT_EQ(r.code, 0) << c.name << "\n" << r.out;
    EXPECT_NE(r.out.find("dry run of `" + c.name + "`"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("checked:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("output folder: " + out.string()), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("cost:"), std::string::npos) << r.out;
    EXPECT_FALSE(has_progress_line(r.out)) << c.name << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out.parent_path())) << c.name;

    const fs::path stdout_file = fresh_dir("dry_run_json.json");
    // The plan's JSON alone on stdout (the human lines go to stderr).
    const CliRun j = run_shell(
        "(" + std::string(RAMPART_BINARY) + " " + c.args + " --out " +
        out.string() + " --dry-run --json > " + stdout_file.string() + ")");
    EXPECT_EQ(j.code, 0) << c.name << "\n" << j.out;
    const json plan = read_json(stdout_file);
    EXPECT_EQ(plan["dry_run"], true) << c.name;
    EXPECT_EQ(plan["command"], c.name);
    EXPECT_EQ(plan["out"]["exists"], false) << c.name;
    EXPECT_FALSE(plan["checked"].empty()) << c.name;
    EXPECT_FALSE(plan["cost"].empty()) << c.name;
    EXPECT_FALSE(fs::exists(out.parent_path())) << c.name;
  }
}

// Invalid: exit 2 naming the field, and still nothing written (no
// error.json: a dry run writes nothing at all).
TEST(DryRun, AnInvalidValueExitsTwoNamingTheFieldAndWritesNothing) {
  for (const Command& c : commands()) {
    const fs::path out = fresh_dir("dry_run_bad_" + folder_name(c.name));
    const CliRun r =
        rampart(c.invalid + " --out " + out.string() + " --dry-run");
    EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out;
    EXPECT_NE(r.out.find(c.field), std::string::npos) << c.name << "\n"
                                                      << r.out;
    EXPECT_EQ(r.out.find("dry run of"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

// A folder that can never be written: under /proc (every mkdir refused,
// whatever the permission bits say) and under a regular file. Runs and
// dry runs alike stop with exit 2 naming --out before anything is
// computed: no progress line, no summary. (cases/wall.toml's run takes
// minutes.)
TEST(DryRun, AnUnusableOutStopsRunsBeforeAnyComputation) {
  const fs::path d = fresh_dir("dry_run_unusable");
  fs::create_directories(d);
  write_text(d / "file", "not a folder\n");
  for (const std::string& out : {std::string("/proc/rampart_dry_run/out"),
                                 (d / "file" / "out").string()})
    for (const Command& c : commands())
      for (const std::string& mode :
           {std::string(""), std::string(" --dry-run")}) {
        const CliRun r = rampart(c.args + " --out " + out + mode);
        EXPECT_EQ(r.code, 2) << c.name << mode << " --out " << out << "\n"
                             << r.out;
        EXPECT_NE(r.out.find("--out = " + out), std::string::npos) << r.out;
        EXPECT_FALSE(has_progress_line(r.out)) << r.out;
        EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
      }
  EXPECT_FALSE(fs::exists("/proc/rampart_dry_run"));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"file"});
}

// A read-only folder: its permission bits refuse everyone but root, so
// the check is only seen to fire when the tests do not run as root.
TEST(DryRun, AReadOnlyOutIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const fs::path d = fresh_dir("dry_run_read_only");
  fs::create_directories(d);
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  const CliRun r = rampart("dem wall --case " + kCases + "wall.toml --out " +
                           (d / "out").string());
  fs::permissions(d, fs::perms::owner_all);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  EXPECT_FALSE(has_progress_line(r.out)) << r.out;
  EXPECT_TRUE(fs::is_empty(d));
}

// The probe that asks the file system leaves nothing behind in a folder
// that exists, and the dry run reports the folder as existing.
TEST(DryRun, AnExistingOutIsLeftAsItWas) {
  const fs::path d = fresh_dir("dry_run_existing");
  fs::create_directories(d);
  write_text(d / "keep.txt", "kept\n");
  const CliRun r =
      rampart("dlo footing --nodes 300 --out " + d.string() + " --dry-run");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(exists, writable)"), std::string::npos) << r.out;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"keep.txt"});
}

// `rampart dem biaxial-study` reads finished runs: a folder that is none
// is refused by the dry run as by the run, writing nothing.
TEST(DryRun, BiaxialStudyChecksItsRunFolders) {
  const fs::path out = fresh_dir("dry_run_biaxial_study");
  const CliRun r = rampart("dem biaxial-study /nonexistent/run --out " +
                           out.string() + " --dry-run");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/run"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// Every computing command lists the flag in its --help.
TEST(DryRun, HelpShowsTheFlag) {
  for (const char* cmd : {"run", "compare", "sweep", "bench tradeoff", "pack",
                          "dem wall", "dem biaxial", "dem biaxial-study",
                          "dlo wall", "dlo blocks", "dlo footing"}) {
    const CliRun r = rampart(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("--dry-run"), std::string::npos) << cmd;
  }
}
