// Fuzz target: a command line. The bytes are the arguments after
// `rampart`, split at each NUL or newline; they go to the very parser the
// executable builds (cli/app.hpp), in the scratch folder (so
// `cases/wall.toml` is a shipped case), and a chosen command's case file
// or study file is loaded with its --set overrides as the command would.
// No command's body runs: nothing is computed or written.
#include <unistd.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "fuzz_support.hpp"
#include "rampart/compare/study/study.hpp"

namespace {

namespace rc = rampart::compare;
using rampart::cli::Cli;
using rampart::cli::Command;

constexpr std::string_view kTarget = "cli_parser";

std::vector<std::string> split_arguments(std::string_view text) {
  std::vector<std::string> args{"rampart"};
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t end =
        text.find_first_of(std::string_view("\0\n", 2), from);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end;
    if (stop > from || end != std::string_view::npos)
      args.emplace_back(text.substr(from, stop - from));
    if (end == std::string_view::npos) break;
    from = end + 1;
  }
  return args;
}

// The values given to the option `name` of `app` (none when it has no
// such option).
std::vector<std::string> given(const CLI::App* app, const std::string& name) {
  const CLI::Option* o = app->get_option_no_throw(name);
  if (o == nullptr) return {};
  return o->results();
}

// What the command reads before it computes: its case file (or the
// built-in default) with its --set overrides, or its study file.
void load_inputs(const Command& c) {
  const CLI::App* app = c.app;
  std::vector<std::string> path = given(app, "--case");
  if (path.empty()) path = given(app, "case");
  const bool takes_case = app->get_option_no_throw("--case") != nullptr ||
                          app->get_option_no_throw("case") != nullptr;
  if (takes_case) {
    const std::string file = path.empty() ? std::string() : path.front();
    rampart::fuzz::expect_refusal_or_success(kTarget, file, [&] {
      (void)rampart::cli::load_case_or_default(file, given(app, "--set"));
    });
  }
  const std::vector<std::string> study = given(app, "study");
  if (!study.empty())
    rampart::fuzz::expect_refusal_or_success(
        kTarget, study.front(), [&] { (void)rc::load_study(study.front()); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  static const bool in_scratch =
      ::chdir(rampart::fuzz::scratch_dir().c_str()) == 0;
  if (!in_scratch) rampart::fuzz::finding(kTarget, "no scratch folder");
  std::vector<std::string> args =
      split_arguments(rampart::fuzz::as_text(data, size));
  // Once every command that computes has --dry-run, the target appends it
  // here and runs the command (cli.run()) instead of load_inputs: the
  // dry run makes every check a run makes.
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  Cli cli;
  std::ostringstream out, err;
  rampart::fuzz::expect_refusal_or_success(kTarget, {}, [&] {
    if (cli.parse(static_cast<int>(argv.size()), argv.data(), out, err))
      return;  // --help, --version or a usage error (exit 2)
    if (const Command* c = cli.chosen()) load_inputs(*c);
  });
  return 0;
}
