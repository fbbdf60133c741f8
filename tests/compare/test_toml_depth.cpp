// The nesting-depth scan that runs before any TOML is parsed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/case/toml_depth.hpp"

using namespace rampart::compare;

namespace {
std::string repeat(const std::string& s, int n, const std::string& sep = "") {
  std::string out;
  for (int k = 0; k < n; ++k) out += (k ? sep : "") + s;
  return out;
}

bool refused(const std::string& text) {
  try {
    check_toml_depth(text, "t.toml");
  } catch (const InputError&) {
    return true;
  }
  return false;
}
}  // namespace

TEST(TomlDepth, EveryKindOfNestingIsCounted) {
  // Table header, dotted key, arrays, inline tables, array of tables.
  EXPECT_TRUE(refused("[" + repeat("a", 100, ".") + "]\n"));
  EXPECT_TRUE(refused(repeat("a", 100, ".") + " = 1\n"));
  EXPECT_TRUE(refused(repeat("a", 100, " . ") + " = 1\n"));
  EXPECT_TRUE(refused("v = " + repeat("[", 100) + repeat("]", 100) + "\n"));
  EXPECT_TRUE(refused("v = " + repeat("{a = ", 100) + "1" + repeat("}", 100)));
  EXPECT_TRUE(refused("[[" + repeat("a", 100, ".") + "]]\n"));
  // Levels add up: a deep header and a deep key under it.
  EXPECT_TRUE(refused("[" + repeat("a", 40, ".") + "]\n" +
                      repeat("b", 40, ".") + " = 1\n"));
  // Arrays spread over lines.
  EXPECT_TRUE(refused("v = " + repeat("[\n", 100) + repeat("]\n", 100)));
}

TEST(TomlDepth, OrdinaryFilesPass) {
  EXPECT_FALSE(refused("[" + repeat("a", 30, ".") + "]\n" +
                       repeat("b", 30, ".") + " = 1\n"));
  // Dots and brackets in values, strings and comments are not nesting.
  const std::string dots = repeat("0.5", 500, ", ");
  EXPECT_FALSE(refused("[axis]\nvalues = [" + dots + "]\n"));
  EXPECT_FALSE(refused("name = \"" + repeat("[a.", 500) + "\"\n"));
  EXPECT_FALSE(refused("name = '" + repeat("{a.", 500) + "'\n"));
  EXPECT_FALSE(refused("s = \"\"\"\n" + repeat("[x.y\n", 500) + "\"\"\"\n"));
  EXPECT_FALSE(refused("s = \"a\\\"" + repeat("[", 500) + "\"\n"));
  EXPECT_FALSE(refused("# " + repeat("[a.", 500) + "\nx = 1\n"));
  EXPECT_FALSE(refused("x = [" + repeat("{a.b = 1.5}", 500, ", ") + "]\n"));
  // Each line's key starts afresh.
  EXPECT_FALSE(refused(repeat("a.b.c = 1\n", 500)));
  EXPECT_FALSE(refused(repeat("[a.b.c]\n", 500)));
}

TEST(TomlDepth, EveryShippedCaseAndStudyPasses) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(
           fs::path(RAMPART_SOURCE_DIR) / "cases")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    const std::string text(std::istreambuf_iterator<char>(in), {});
    EXPECT_NO_THROW(check_toml_depth(text, e.path().string())) << e.path();
    ++files;
  }
  EXPECT_GT(files, 10);
}

TEST(TomlDepth, TheCaseLoaderRefusesBeforeParsing) {
  const std::string deep = "[" + repeat("a", 100000, ".") + "]\n";
  try {
    load_case_string(deep, {}, "deep.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.toml:1: nesting deeper"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.key(), "a");
  }
  // A --set value nested too deep is no value of its field.
  try {
    load_case_string("", {"wall.friction=" + repeat("[", 100000)}, "c.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "wall.friction");
  }
}
