// What a fuzz target accepts and what it reports (docs/validation.md,
// "Fuzzing"). Every target feeds its bytes to a reader and the checks a
// run makes before computing, and
//   - accepts an exit-2 refusal that names what it refuses: an InputError
//     whose key() is non-empty, or, for a fault of the document as a whole
//     (TOML syntax, nesting depth, an unreadable file), whose message
//     names the document; a PackingFormatError or an Invalid whose field
//     is non-empty; a JSON exception parsing a packing document;
//   - reports everything else as a finding and aborts, so libFuzzer keeps
//     the input: an exception of any other type, an exit-2 error that
//     names nothing, an options struct the adapters passed that its own
//     validate() refuses without a field. Crashes, hangs (-timeout) and
//     sanitizer reports are libFuzzer's and the sanitizers' own findings.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "rampart/base/invalid.hpp"

namespace rampart::fuzz {

// Prints "rampart fuzz finding (target): what" on stderr and aborts.
[[noreturn]] void finding(std::string_view target, std::string_view what);

// Runs `body`; an accepted refusal (above) returns normally, anything else
// is a finding. `document` is the name the reader gives the input in its
// messages ("<case>", the study file's path); empty: none.
void expect_refusal_or_success(std::string_view target,
                               std::string_view document,
                               const std::function<void()>& body);

// Same, for a command line: a fault of a whole file (the case file that
// cannot be read) names it as the user wrote it, quoted ('cases/x.toml'),
// so a refusal quoting one of `arguments` names what it refuses.
void expect_refusal_or_success(std::string_view target,
                               const std::vector<std::string>& arguments,
                               const std::function<void()>& body);

// A module's validate() on options an adapter built: a refusal without a
// field is a finding.
template <class Options>
void expect_named_validate(std::string_view target, const Options& o,
                           std::string_view what) {
  Invalid why;
  if (!o.validate(&why) && why.field.empty())
    finding(target,
            std::string(what) + ": refused without a field: " + why.message());
}

// A scratch folder of this process (removed at exit) whose entries are
// links to the shipped cases' files and folders (cases/*), so that a
// study's `base = "../wall.toml"` or a command line's `cases/wall.toml`
// resolves as in the source tree; `studies/` and `cases/studies/` in it
// are real folders the targets may write their input into.
const std::filesystem::path& scratch_dir();

// The input as text (bytes as given; a NUL stays in the text).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace rampart::fuzz

// libFuzzer's entry point, defined by each target.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size);
