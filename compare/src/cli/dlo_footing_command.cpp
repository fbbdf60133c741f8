// rampart dlo footing [options] --out DIR [--json]: the bearing capacity
// of a strip footing (the Prandtl check), as the case of a `dlo-footing`
// scene built from the options.
#include <memory>

#include "cli/case_options.hpp"
#include "cli/commands.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"

namespace rampart::cli {
namespace {

struct DloFootingArgs {
  CaseOptionValues options;
  std::string out;
  bool json = false, dry_run = false, strict = false, force = false;
};

void run_dlo_footing(const DloFootingArgs& a) {
  try {
    compare::Case c;
    c.set("scene.kind", std::string("dlo-footing"));
    apply_case_options("dlo footing", a.options, &c);
    c.validate();
    claim_out_dir(a.out, c, a.force);
    plan_or_run(
        "dlo footing", a.out, a.dry_run, a.json,
        [&c] { return compare::plan_dlo_footing_job(c); },
        [&] {
          report(compare::run_dlo_footing_job(c, a.out), a.out, a.json,
                 a.strict);
        });
  } catch (const compare::InputError& e) {
    throw with_option_names("dlo footing", e);
  }
}

}  // namespace

Command add_dlo_footing_command(CLI::App& dlo) {
  auto a = std::make_shared<DloFootingArgs>();
  CLI::App* footing = dlo.add_subcommand(
      "footing", "strip footing bearing capacity (validation)");
  add_case_options(footing, "dlo footing", &a->options);
  add_out_option(footing, &a->out)->required();
  add_json_flag(footing, &a->json);
  add_strict_flag(footing, &a->strict);
  add_dry_run_flag(footing, &a->dry_run);
  add_force_flag(footing, &a->force);
  return {footing,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] { run_dlo_footing(*a); },
          {}};
}

}  // namespace rampart::cli
