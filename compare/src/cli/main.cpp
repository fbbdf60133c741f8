// The rampart command line (docs/user-guide.md): subcommands over the
// library modules (one file each, commands.hpp), exit codes 0 / 1 / 2
// (invalid input) / 3 (failed solve); the parsing and the mapping of
// exceptions to exit codes are in app.cpp.
#include "cli/app.hpp"

int main(int argc, char** argv) { return rampart::cli::run_cli(argc, argv); }
