// Private: a module names a refused field as its own struct does ("phi",
// "condition"); the user wrote a case key ("dlo.phi", "wall.condition").
// Each adapter keeps a table from one to the other, so its errors name the
// key without ever reading the message.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rampart/base/invalid.hpp"
#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

struct CaseKey {
  std::string_view field;  // as the module names it
  std::string_view key;    // the case key that fed it
};

// The case key that fed `field`: the table's entry, else `field` itself
// when it is a case key (the DEM scenes name their fields so); nullopt when
// neither, i.e. the case sets no such value.
std::optional<std::string> case_key_of(std::string_view field,
                                       std::span<const CaseKey> table);

// Throws the failure under the case key that fed it: InputError (exit 2)
// with the message renamed to the key; when no case key fed the field, an
// Error with kFailure, since the adapter itself built a value its module
// refuses (an internal error, not the user's).
[[noreturn]] void throw_refused(const Invalid& why,
                                std::span<const CaseKey> table,
                                std::string_view where = {});

// c.get_int(key) for a module field that is an int; InputError naming the
// key when the value does not fit one.
int int_field(const Case& c, std::string_view key);

}  // namespace rampart::compare
