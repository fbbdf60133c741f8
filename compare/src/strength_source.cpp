#include "rampart/compare/strength_source.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>

#include "rampart/compare/dem_biaxial_job.hpp"

namespace rampart::compare {
namespace {

nlohmann::json biaxial_inputs(const Case& c) {
  const nlohmann::json all = biaxial_case_for(c).to_json();
  nlohmann::json in;
  in["scene"]["seed"] = all.at("scene").at("seed");
  for (const char* table : {"particles", "packing", "dem", "biaxial"})
    in[table] = all.at(table);
  in["output"]["interval"] = all.at("output").at("interval");
  return in;
}

}  // namespace

Case biaxial_case_for(const Case& c) {
  Case b = c;
  b.set("scene.kind", std::string("biaxial"));
  return b;
}

std::string biaxial_content_hash(const Case& c) {
  // nlohmann::json objects keep their keys sorted, so dump() is canonical.
  const std::string text = biaxial_inputs(c).dump();
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json cached_biaxial_summary(const Case& c,
                                      const std::filesystem::path& cache,
                                      bool* reused) {
  const std::string hash = biaxial_content_hash(c);
  const std::filesystem::path dir = cache / hash;
  std::ifstream in(dir / "summary.json");
  if (in) {
    try {
      nlohmann::json s = nlohmann::json::parse(in);
      // The same inputs, not just the same hash.
      if (s.value("scene", "") == "biaxial" && s.contains("case")) {
        const nlohmann::json mine = biaxial_inputs(c);
        nlohmann::json theirs;
        theirs["scene"]["seed"] = s["case"]["scene"]["seed"];
        for (const char* table : {"particles", "packing", "dem", "biaxial"})
          theirs[table] = s["case"][table];
        theirs["output"]["interval"] = s["case"]["output"]["interval"];
        if (mine == theirs) {
          if (reused) *reused = true;
          return s;
        }
      }
    } catch (const nlohmann::json::exception&) {
      // An unreadable summary is a run to redo.
    }
  }
  if (reused) *reused = false;
  return run_dem_biaxial_job(biaxial_case_for(c), dir);
}

}  // namespace rampart::compare
