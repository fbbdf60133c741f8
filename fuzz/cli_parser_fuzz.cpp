// Fuzz target: a command line. The bytes are the arguments after
// `rampart`, split at each NUL or newline; `--dry-run` is appended (the
// dry run makes every check a run makes, computing nothing), and they go
// to the very parser the executable builds (cli/app.hpp), in the scratch
// folder (so `cases/wall.toml` is a shipped case). The chosen command's
// body then runs as a dry run: case or study loaded with its --set
// overrides, the scene's checks, the output folder's usability, the plan.
// `theory`, which has no dry run, is parsed only: its body is the
// computation (characteristics nets of a few hundred milliseconds), and
// its options are CLI11's checked ranges. `case keys`, which has no dry
// run either, is parsed only too (its body prints the schema).
#include <unistd.h>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "fuzz_support.hpp"

namespace {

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  static const bool in_scratch =
      ::chdir(rampart::fuzz::scratch_dir().c_str()) == 0;
  if (!in_scratch) rampart::fuzz::finding(kTarget, "no scratch folder");
  std::vector<std::string> args =
      split_arguments(rampart::fuzz::as_text(data, size));
  if (args.size() < 2 || (args[1] != "theory" && args[1] != "case"))
    args.emplace_back("--dry-run");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  Cli cli;
  std::ostringstream out, err;
  rampart::fuzz::expect_refusal_or_success(kTarget, args, [&] {
    if (cli.parse(static_cast<int>(argv.size()), argv.data(), out, err))
      return;  // --help, --version or a usage error (exit 2)
    const Command* c = cli.chosen();
    if (c == nullptr) rampart::fuzz::finding(kTarget, "no command chosen");
    // After a `--` the appended flag is a positional argument: a command
    // whose dry run is not on never runs here (it would compute).
    const CLI::Option* dry = c->app->get_option_no_throw("--dry-run");
    if (dry == nullptr || dry->count() == 0) return;
    // The body itself, so that its exception reaches the finding rule
    // (Cli::run would map it to an exit code first).
    std::streambuf* saved_out = std::cout.rdbuf(out.rdbuf());
    std::streambuf* saved_err = std::cerr.rdbuf(err.rdbuf());
    struct Restore {
      std::streambuf *o, *e;
      ~Restore() {
        std::cout.rdbuf(o);
        std::cerr.rdbuf(e);
      }
    } restore{saved_out, saved_err};
    c->run();
  });
  return 0;
}
