#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rampart/compare/core/csv.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

using Cells = std::vector<std::string>;

TEST(Csv, RejectsWrongWidthAndEmptyHeader) {
  EXPECT_THROW(CsvWriter({}), std::invalid_argument);
  CsvWriter csv({"t", "x", "y"});
  csv.add_row({0, 1, 2});
  EXPECT_THROW(csv.add_row({1, 2}), std::invalid_argument);
  EXPECT_THROW(csv.add_row({1, 2, 3, 4}), std::invalid_argument);
  EXPECT_EQ(csv.rows(), 1u);
  EXPECT_EQ(csv.str(), "t,x,y\n0,1,2\n");
}

TEST(Csv, DoublesRoundTrip) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  CsvWriter csv({"value"});
  std::vector<double> values = {0.1 + 0.2, 1.0 / 3.0, 5e-324, -0.0, 1e22};
  for (int i = 0; i < 1000; ++i) {
    values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  }
  for (double v : values) csv.add_row({v});
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "value");
  for (double v : values) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(std::strtod(line.c_str(), nullptr), v) << line;
  }
  EXPECT_FALSE(std::getline(lines, line));
}

TEST(Csv, QuotesHeaderCellsThatNeedIt) {
  CsvWriter csv({"d/H", "force, N", "say \"hi\""});
  EXPECT_EQ(csv.str(), "d/H,\"force, N\",\"say \"\"hi\"\"\"\n");
}

TEST(Csv, QuotesCellsWithSeparatorsQuotesAndLineBreaks) {
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_cell("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_line({"a", "b,c", ""}), "a,\"b,c\",\n");
  EXPECT_EQ(csv_line({}), "\n");
}

TEST(Csv, ParsesHeaderAndRows) {
  const CsvTable t = parse_csv("a,b,c\n1,2,3\n4,,6\n");
  EXPECT_EQ(t.header, (Cells{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (Cells{"1", "2", "3"}));
  EXPECT_EQ(t.rows[1], (Cells{"4", "", "6"}));
  EXPECT_EQ(t.column("c"), 2);
  EXPECT_EQ(t.column("d"), -1);
}

TEST(Csv, ParsesQuotedCellsAndBothLineEnds) {
  const CsvTable t = parse_csv(
      "\"force, N\",\"say \"\"hi\"\"\"\r\n\"two\nlines\",\"\"\r\nlast,\n"
      "no break");
  EXPECT_EQ(t.header, (Cells{"force, N", "say \"hi\""}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (Cells{"two\nlines", ""}));
  EXPECT_EQ(t.rows[1], (Cells{"last", ""}));
  EXPECT_EQ(t.rows[2], (Cells{"no break"}));
}

TEST(Csv, ParsesEmptyTextAsNoHeaderAndKeepsLoneCarriageReturns) {
  const CsvTable empty = parse_csv("");
  EXPECT_TRUE(empty.header.empty());
  EXPECT_TRUE(empty.rows.empty());
  const CsvTable t = parse_csv("a\rb\n");
  EXPECT_EQ(t.header, (Cells{"a\rb"}));
  EXPECT_TRUE(t.rows.empty());
}

TEST(Csv, RejectsAnOpenQuoteAndTextAfterAClosingQuote) {
  EXPECT_THROW(parse_csv("a\n\"open,1\n"), std::invalid_argument);
  try {
    parse_csv("a,b\n1,\"2\"x\n");
    FAIL() << "no std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("record 2"), std::string::npos)
        << e.what();
  }
}

TEST(Csv, ReadsWhatItWrites) {
  const Cells cells = {"plain", "a,b", "say \"hi\"", "two\r\nlines", ""};
  const CsvTable t = parse_csv(csv_line(cells) + csv_line(cells));
  EXPECT_EQ(t.header, cells);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], cells);
}

TEST(Csv, NumericColumnsByName) {
  CsvWriter csv({"x", "y, m", "z"});
  csv.add_row({1.5, NAN, -INFINITY});
  csv.add_row({0.1 + 0.2, 1e-300, 2});
  CsvTable t = parse_csv(csv.str() + "7\n8,text,9\n");
  const auto columns = numeric_columns(t, {"y, m", "x", "missing"});
  ASSERT_EQ(columns.size(), 3u);
  const std::vector<double>& x = columns.at("x");
  const std::vector<double>& y = columns.at("y, m");
  ASSERT_EQ(x.size(), 4u);
  EXPECT_EQ(x[0], 1.5);
  EXPECT_EQ(x[1], 0.1 + 0.2);
  EXPECT_EQ(x[2], 7);
  EXPECT_EQ(x[3], 8);
  ASSERT_EQ(y.size(), 4u);
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_EQ(y[1], 1e-300);
  EXPECT_TRUE(std::isnan(y[2]));  // row too short
  EXPECT_TRUE(std::isnan(y[3]));  // not a number
  for (double v : columns.at("missing")) EXPECT_TRUE(std::isnan(v));
  EXPECT_EQ(columns.at("missing").size(), 4u);
  EXPECT_EQ(numeric_columns(t, {"z"}).at("z")[0], -INFINITY);
}

TEST(Csv, ReadsAFileAndNothingForAMissingOne) {
  const fs::path dir = fs::temp_directory_path() /
                       ("rampart_csv_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CsvWriter csv({"a", "b"});
  csv.add_row({1, 2});
  csv.write(dir / "t.csv");
  const std::optional<CsvTable> t = read_csv_file(dir / "t.csv");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->header, (Cells{"a", "b"}));
  ASSERT_EQ(t->rows.size(), 1u);
  EXPECT_EQ(t->rows[0], (Cells{"1", "2"}));
  EXPECT_FALSE(read_csv_file(dir / "missing.csv").has_value());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rampart::compare
