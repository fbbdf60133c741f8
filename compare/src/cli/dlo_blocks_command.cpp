// rampart dlo blocks --packing P --condition A|B [options] --out DIR
// [--json]: rigid-block limit analysis of a wall on a packing, as the case
// of a `dlo-blocks` scene built from the options.
#include <memory>

#include "cli/case_options.hpp"
#include "cli/commands.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"

namespace rampart::cli {
namespace {

struct DloBlocksArgs {
  CaseOptionValues options;
  std::string out;
  bool json = false, dry_run = false, strict = false, force = false;
};

void run_dlo_blocks(const DloBlocksArgs& a) {
  try {
    compare::Case c;
    c.set("scene.kind", std::string("dlo-blocks"));
    apply_case_options("dlo blocks", a.options, &c);
    c.validate();
    claim_out_dir(a.out, c, a.force);
    plan_or_run(
        "dlo blocks", a.out, a.dry_run, a.json,
        [&c] { return compare::plan_dlo_blocks_job(c); },
        [&] {
          report(compare::run_dlo_blocks_job(c, a.out), a.out, a.json,
                 a.strict);
        });
  } catch (const compare::InputError& e) {
    throw with_option_names("dlo blocks", e);
  }
}

}  // namespace

Command add_dlo_blocks_command(CLI::App& dlo) {
  auto a = std::make_shared<DloBlocksArgs>();
  CLI::App* blocks = dlo.add_subcommand(
      "blocks",
      "rigid-block limit analysis of a wall on an in-situ packing: K, "
      "mechanism");
  add_case_options(blocks, "dlo blocks", &a->options);
  add_out_option(blocks, &a->out)->required();
  add_json_flag(blocks, &a->json);
  add_strict_flag(blocks, &a->strict);
  add_dry_run_flag(blocks, &a->dry_run);
  add_force_flag(blocks, &a->force);
  return {blocks,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] { run_dlo_blocks(*a); },
          {}};
}

}  // namespace rampart::cli
