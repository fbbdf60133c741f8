// The subcommands of `rampart`, one file each (<name>_command.cpp). Each
// adds itself to its parent and returns what main() runs when it is the
// one given.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/command.hpp"

namespace rampart::cli {

Command add_run_command(CLI::App& app);
Command add_pack_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_tradeoff_command(CLI::App& bench);
Command add_dem_wall_command(CLI::App& dem);
Command add_dem_biaxial_command(CLI::App& dem);
Command add_biaxial_study_command(CLI::App& dem);
Command add_theory_command(CLI::App& app);
Command add_case_keys_command(CLI::App& case_group);
Command add_dlo_wall_command(CLI::App& dlo);
Command add_dlo_blocks_command(CLI::App& dlo);
Command add_dlo_footing_command(CLI::App& dlo);
Command add_completion_command(CLI::App& app);
Command add_man_command(CLI::App& app);

}  // namespace rampart::cli
