// Rigid-block limit analysis benchmark: time and LP size of the passive
// wall (condition A, smooth wall) on void-free in-situ Voronoi packings
// of about 300, 1000, 3000 and 10 000 blocks (Halton seeds, 1 m2 cells,
// width = 4 x height), per LP backend. Prints a table; decides nothing.
//
//   build/bench_blocks [--counts 300,1000,...] [--solvers ipm,glpk,ipopt]
//                      [--time-limit S] [--chamfer F] [--seeds KIND]
//                      [--seed N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "rampart/dlo/block_wall.hpp"
#include "rampart/packing/chamfer.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/voronoi.hpp"

using namespace rampart;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

packing::SeedKind g_seeds = packing::SeedKind::kHalton;
std::uint64_t g_seed = 1;

packing::Packing in_situ(int count, double chamfer) {
  const double H = std::sqrt(count / 4.0);
  const packing::Rect domain{0, 0, 4 * H, H};
  packing::SeedOptions so;
  so.kind = g_seeds;
  so.count = count;
  so.seed = g_seed;
  packing::TessellationOptions to;
  to.min_edge = 0.003;
  packing::Packing p =
      packing::tessellate(domain, packing::make_seeds(domain, so), to);
  if (chamfer <= 0) return p;
  packing::Packing cut;
  std::string why;
  if (!packing::chamfer(p, chamfer, &cut, &why)) {
    std::fprintf(stderr, "chamfer: %s\n", why.c_str());
    std::exit(2);
  }
  return cut;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> counts = {"300", "1000", "3000", "10000"};
  std::vector<std::string> solvers = {"ipm", "glpk", "ipopt"};
  double time_limit = 600, chamfer = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--counts") && i + 1 < argc)
      counts = split(argv[++i]);
    else if (!std::strcmp(argv[i], "--solvers") && i + 1 < argc)
      solvers = split(argv[++i]);
    else if (!std::strcmp(argv[i], "--time-limit") && i + 1 < argc)
      time_limit = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--chamfer") && i + 1 < argc)
      chamfer = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      g_seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc &&
             !packing::parse_seed_kind(argv[++i], &g_seeds))
      return 2;
  }
  std::printf("%7s %10s %8s %8s %7s %10s %8s %12s %9s %s\n", "blocks",
              "interfaces", "rows", "columns", "solver", "seconds", "iters",
              "lambda_N/m", "K", "end");
  for (const std::string& c : counts) {
    const packing::Packing pk = in_situ(std::atoi(c.c_str()), chamfer);
    dlo::BlockWallOptions o;
    dlo::BlockWallGeometry g;
    dlo::BlockProblem p;
    Invalid why;
    if (!dlo::block_wall_problem(pk, o, &p, &g, &why)) {
      std::fprintf(stderr, "bench_blocks: %s\n", why.message().c_str());
      return 2;
    }
    for (const std::string& s : solvers) {
      dlo::BlockSolveOptions so;
      so.solver = s;
      so.time_limit = time_limit;
      const dlo::BlockResult r = dlo::solve_blocks(p, so);
      std::printf("%7zu %10zu %8d %8d %7s %10.2f %8d %12.6g %9.5f %s\n",
                  p.blocks.size(), p.interfaces.size(), r.lp_rows, r.lp_columns,
                  s.c_str(), r.seconds, r.lp_iterations, r.lambda,
                  r.ok() ? dlo::block_wall_K(r.lambda, g) : NAN,
                  r.ok() ? "optimal" : r.message.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
