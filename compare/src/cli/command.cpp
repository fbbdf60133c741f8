#include "cli/command.hpp"

#include <iostream>

#include "rampart/compare/case/default_case.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::cli {

namespace rc = rampart::compare;
namespace fs = std::filesystem;

CLI::App* add_group(CLI::App& parent, const std::string& name,
                    const std::string& help) {
  CLI::App* group = parent.add_subcommand(name, help);
  group->require_subcommand(1);
  return group;
}

CLI::Option* add_out_option(CLI::App* app, std::string* out,
                            const std::string& help) {
  return app->add_option("--out", *out, help);
}

CLI::Option* add_set_option(CLI::App* app, std::vector<std::string>* set) {
  return app->add_option("--set", *set,
                         "override a case field: key.path=value (repeatable)");
}

CLI::Option* add_json_flag(CLI::App* app, bool* json) {
  return app->add_flag("--json", *json, "print the summary JSON on stdout");
}

void add_case_file_options(CLI::App* app, CaseFileArgs* args) {
  app->add_option("--case", args->case_path, "case file (TOML)")->required();
  add_set_option(app, &args->overrides);
  add_out_option(app, &args->out)->required();
  add_json_flag(app, &args->json);
}

rc::Case load_case_or_default(const std::string& path,
                              const std::vector<std::string>& overrides) {
  return path.empty() ? rc::load_case_string(rampart::kDefaultCase, overrides)
                      : rc::load_case_file(path, overrides);
}

void report(const nlohmann::json& summary, const fs::path& dir, bool json) {
  if (json) std::cout << summary.dump(2) << "\n";
  std::cerr << "rampart: wrote " << dir.string() << "/ (summary.json)\n";
}

int report_failure(const std::exception& e,
                   const std::optional<fs::path>& out_dir) {
  const rc::ExitCode code = rc::exit_code_of(e);
  std::cerr << "rampart: "
            << (code == rc::ExitCode::kInvalidInput ? "invalid input: " : "")
            << e.what() << "\n";
  if (out_dir) {
    try {
      rc::write_error_file(*out_dir, e);
    } catch (const std::exception&) {
      // The error itself was reported above; a second failure adds nothing.
    }
  }
  return static_cast<int>(code);
}

}  // namespace rampart::cli
