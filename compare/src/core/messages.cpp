#include "rampart/compare/core/messages.hpp"

#include <atomic>

namespace rampart::compare {
namespace {

// Set once from the command line before any work starts; atomic because
// a comparison's worker threads read it.
std::atomic<bool> g_quiet{false};

}  // namespace

void set_quiet(bool quiet) { g_quiet.store(quiet); }
bool quiet() { return g_quiet.load(); }

}  // namespace rampart::compare
