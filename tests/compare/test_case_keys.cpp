// `rampart case keys`: the listing of the case schema.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_helpers.hpp"
#include "rampart/compare/case/case_schema.hpp"

namespace rampart::compare {
namespace {

using rampart_test::CliRun;

// `rampart case keys` lists the schema: every key once, in its order, with
// type, default, unit, rule and description; a prefix narrows it; a prefix
// no key has is exit 2 naming it.
TEST(Cli, CaseKeysListsEverySchemaKeyWithItsUnitAndRule) {
  const CliRun r = rampart_test::rampart("case keys --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json keys = nlohmann::json::parse(r.out);
  const auto schema = case_schema();
  ASSERT_EQ(keys.size(), schema.size());
  for (std::size_t i = 0; i < schema.size(); ++i) {
    EXPECT_EQ(keys[i]["key"], std::string(schema[i].key));
    EXPECT_EQ(keys[i]["default"], to_toml_literal(schema[i].default_value));
    EXPECT_EQ(keys[i]["rule"], schema[i].rule.describe());
  }
  auto entry = [&](const std::string& key) {
    for (const auto& k : keys)
      if (k["key"] == key) return k;
    ADD_FAILURE() << key;
    return nlohmann::json();
  };
  EXPECT_EQ(entry("wall.velocity")["unit"], "m/s");
  EXPECT_EQ(entry("wall.velocity")["description"], "wall speed");
  EXPECT_EQ(entry("wall.velocity")["type"], "number");
  EXPECT_EQ(entry("particles.density")["unit"], "kg/m3");
  EXPECT_EQ(entry("design.action")["unit"], "kN/m");
  EXPECT_EQ(entry("dem.compact")["type"], "bool");
  const CliRun wall = rampart_test::rampart("case keys wall.");
  ASSERT_EQ(wall.code, 0) << wall.out;
  EXPECT_NE(wall.out.find("wall.velocity  (number, default 0.006, unit m/s)"),
            std::string::npos)
      << wall.out;
  EXPECT_EQ(wall.out.find("dem.dt"), std::string::npos);
  const CliRun none = rampart_test::rampart("case keys nothing.here");
  EXPECT_EQ(none.code, 2) << none.out;
  EXPECT_NE(none.out.find("PREFIX"), std::string::npos) << none.out;
}

// docs/case-keys.md's table is the listing itself, so the docs cannot
// drift from the schema: a key added, renamed or given another default
// fails here until the table is made again (the command is in the file).
TEST(CaseKeys, TheDocsTableIsTheMarkdownListing) {
  const CliRun r = rampart_test::rampart("case keys --markdown");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string doc = rampart_test::read_text(
      std::string(RAMPART_SOURCE_DIR) + "/docs/case-keys.md");
  const std::size_t table = doc.find("\n| key | type |");
  ASSERT_NE(table, std::string::npos);
  EXPECT_EQ(doc.substr(table + 1), r.out)
      << "docs/case-keys.md is out of date: build/rampart case keys "
         "--markdown makes its table";
  EXPECT_NE(r.out.find("| `wall.travel_dH` | number | `1.0` | - |"),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace rampart::compare
