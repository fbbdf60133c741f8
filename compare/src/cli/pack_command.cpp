// rampart pack --domain W H --count N [options] --out DIR [--json]: a
// Voronoi packing (packing.json, packing.svg, summary.json), as the case
// of a `pack` scene built from the options.
#include <memory>

#include "cli/case_options.hpp"
#include "cli/commands.hpp"
#include "rampart/compare/jobs/pack_job.hpp"

namespace rampart::cli {
namespace {

struct PackArgs {
  CaseOptionValues options;
  std::string out;
  bool json = false, dry_run = false, strict = false, force = false;
};

void run_pack(const PackArgs& a) {
  try {
    compare::Case c;
    c.set("scene.kind", std::string("pack"));
    apply_case_options("pack", a.options, &c);
    c.validate();
    claim_out_dir(a.out, c, a.force);
    plan_or_run(
        "pack", a.out, a.dry_run, a.json,
        [&c] { return compare::plan_pack_job(c); },
        [&] {
          report(compare::run_pack_job(c, a.out), a.out, a.json, a.strict);
        });
  } catch (const compare::InputError& e) {
    throw with_option_names("pack", e);
  }
}

}  // namespace

Command add_pack_command(CLI::App& app) {
  auto a = std::make_shared<PackArgs>();
  CLI::App* pack = app.add_subcommand(
      "pack",
      "make a Voronoi packing: packing.json, packing.svg, summary.json");
  add_case_options(pack, "pack", &a->options);
  pack->get_option("--imc-area")
      ->excludes(pack->get_option("--imc-circularity"));
  add_out_option(pack, &a->out)->required();
  add_json_flag(pack, &a->json);
  add_strict_flag(pack, &a->strict);
  add_dry_run_flag(pack, &a->dry_run);
  add_force_flag(pack, &a->force);
  return {pack,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] { run_pack(*a); },
          {}};
}

}  // namespace rampart::cli
