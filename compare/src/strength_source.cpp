#include "rampart/compare/strength_source.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>

#include "rampart/compare/dem_biaxial_job.hpp"

namespace rampart::compare {
namespace {

// The sections of a resolved case (its JSON form) a biaxial run reads;
// throws nlohmann::json::exception when one is missing.
nlohmann::json biaxial_inputs(const nlohmann::json& all) {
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
  const std::string text = biaxial_inputs(c.to_json()).dump();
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
        if (biaxial_inputs(c.to_json()) == biaxial_inputs(s["case"])) {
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
