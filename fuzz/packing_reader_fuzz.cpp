// Fuzz target: a packing.json. The bytes are parsed as JSON (a syntax
// error or a number past a double is the document's: the blocks scene
// refuses every JSON exception under blocks.packing), then read as a
// tessellation (packing_from_json, which runs check_packing) and, when it holds
// a particle list, as particles.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "rampart/packing/packing_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  rampart::fuzz::expect_refusal_or_success(
      "packing_reader", std::string_view(), [&] {
        (void)rampart::packing::packing_from_json(document);
        if (document.is_object() && document.contains("particles"))
          (void)rampart::packing::particles_from_json(document);
      });
  return 0;
}
