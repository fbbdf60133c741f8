// Fuzz target: a case file. The bytes are the TOML text; the case is
// loaded (schema, presets, cross-field rules) and, for its scene.kind,
// converted to the options of the modules that would run it, each
// validated, as a run does before it computes. Nothing is simulated,
// solved or written.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/jobs/dem_biaxial_job.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"
#include "rampart/compare/jobs/pack_job.hpp"
#include "rampart/compare/jobs/strength_source.hpp"

namespace {

namespace rc = rampart::compare;
using rampart::fuzz::expect_named_validate;

constexpr std::string_view kTarget = "case_loader";

void check_dlo_wall(const rc::Case& c) {
  expect_named_validate(kTarget, rc::dlo_wall_options(c), "dlo::WallOptions");
  expect_named_validate(kTarget, rc::dlo_solver_options(c), "dlo::DloOptions");
}

// The checks the comparison's start stage makes (compare_job.cpp), and
// the DLO case it derives for its first (phi, delta) pair.
void check_compare(const rc::Case& c) {
  rc::Case wall = c;
  wall.set("scene.kind", std::string("wall"));
  expect_named_validate(kTarget, rc::dem_wall_options(wall),
                        "dem::WallSceneOptions");
  if (c.get_string("compare.phi_source") == "biaxial")
    expect_named_validate(kTarget,
                          rc::dem_biaxial_options(rc::biaxial_case_for(c)),
                          "dem::BiaxialSceneOptions");
  else
    check_dlo_wall(rc::dlo_wall_case_for(c, c.get_double("compare.phi"),
                                         c.get_double("compare.phi")));
}

// The module options of the scene the case describes (run_scene.cpp).
void check_scene(const rc::Case& c) {
  const std::string& kind = c.get_string("scene.kind");
  if (kind == "pack") {
    expect_named_validate(kTarget, rc::pack_seed_options(c),
                          "packing::SeedOptions");
    if (c.get_string("packing.imc.target") != "none")
      rc::check_imc_options(rc::pack_imc_options(c),
                            {0.0, 0.0, c.get_double("packing.width"),
                             c.get_double("packing.height")},
                            static_cast<int>(c.get_int("packing.count")));
  } else if (kind == "wall") {
    expect_named_validate(kTarget, rc::dem_wall_options(c),
                          "dem::WallSceneOptions");
  } else if (kind == "biaxial") {
    expect_named_validate(kTarget, rc::dem_biaxial_options(c),
                          "dem::BiaxialSceneOptions");
  } else if (kind == "dlo-wall") {
    check_dlo_wall(c);
  } else if (kind == "dlo-footing") {
    expect_named_validate(kTarget, rc::dlo_footing_options(c),
                          "dlo::FootingOptions");
    expect_named_validate(kTarget, rc::dlo_solver_options(c),
                          "dlo::DloOptions");
  } else if (kind == "dlo-blocks") {
    expect_named_validate(kTarget, rc::block_wall_options(c),
                          "dlo::BlockWallOptions");
  } else if (kind == "compare") {
    check_compare(c);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string_view text = rampart::fuzz::as_text(data, size);
  rampart::fuzz::expect_refusal_or_success(kTarget, "<case>", [&] {
    check_scene(rc::load_case_string(text, {}, "<case>"));
  });
  return 0;
}
