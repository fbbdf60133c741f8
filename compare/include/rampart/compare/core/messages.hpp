// Whether rampart says what it is doing: the progress lines, the
// predicted run time, "wrote DIR/" and the like on stderr. `--quiet`
// silences them; warnings, errors and what a command was asked to print
// (a dry run's plan, --json) are never silenced.
#pragma once

namespace rampart::compare {

void set_quiet(bool quiet);
bool quiet();

}  // namespace rampart::compare
