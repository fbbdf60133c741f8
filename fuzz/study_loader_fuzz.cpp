// Fuzz target: a study file. The bytes are written as the study file
// studies/study.toml of the scratch folder (fuzz_support.hpp), whose
// ../<case>.toml are the shipped cases, then read and expanded by
// load_study: every field, every axis and every expanded case checked.
// Nothing is run or written beyond the study file itself.
#include <cstdint>
#include <fstream>

#include "fuzz_support.hpp"
#include "rampart/compare/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::filesystem::path file =
      rampart::fuzz::scratch_dir() / "studies" / "study.toml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data),
              static_cast<std::streamsize>(size));
  }
  rampart::fuzz::expect_refusal_or_success("study_loader", file.string(), [&] {
    (void)rampart::compare::load_study(file);
  });
  return 0;
}
