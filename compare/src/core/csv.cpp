#include "rampart/compare/core/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/units.hpp"

namespace rampart::compare {
namespace {

// The length of the line break at `i` (LF or CRLF), 0 when there is none.
// A lone CR is text: only a CR before an LF ends a record.
std::size_t line_break_at(std::string_view text, std::size_t i) {
  if (i >= text.size()) return 0;
  if (text[i] == '\n') return 1;
  if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') return 2;
  return 0;
}

bool ends_cell(std::string_view text, std::size_t i) {
  return i >= text.size() || text[i] == ',' || line_break_at(text, i) > 0;
}

[[noreturn]] void malformed(std::size_t record, const std::string& what) {
  throw std::invalid_argument("CSV record " + std::to_string(record) + ": " +
                              what);
}

// The quoted cell opening at text[i] (a quote); leaves `i` after its
// closing quote.
std::string quoted_cell(std::string_view text, std::size_t& i,
                        std::size_t record) {
  std::string cell;
  for (++i;; ++i) {
    if (i >= text.size()) malformed(record, "a quoted cell is not closed");
    if (text[i] != '"') {
      cell += text[i];
    } else if (i + 1 < text.size() && text[i + 1] == '"') {
      cell += '"';
      ++i;
    } else {
      ++i;
      break;
    }
  }
  if (!ends_cell(text, i)) malformed(record, "text after a closing quote");
  return cell;
}

// The record starting at text[i]; leaves `i` after its line break.
std::vector<std::string> record_at(std::string_view text, std::size_t& i,
                                   std::size_t record) {
  std::vector<std::string> cells;
  for (;;) {
    if (i < text.size() && text[i] == '"') {
      cells.push_back(quoted_cell(text, i, record));
    } else {
      const std::size_t from = i;
      while (!ends_cell(text, i)) ++i;
      cells.emplace_back(text.substr(from, i - from));
    }
    if (i < text.size() && text[i] == ',') {
      ++i;
      continue;
    }
    i += line_break_at(text, i);
    return cells;
  }
}

// The whole cell as a number, NaN when it is not one.
double number_of(const std::string& cell) {
  double value = NAN;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  return ec == std::errc() && ptr == end ? value : NAN;
}

}  // namespace

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k) line += ',';
    line += csv_cell(cells[k]);
  }
  return line + "\n";
}

CsvWriter::CsvWriter(std::vector<std::string> header)
    : header_(std::move(header)) {
  if (header_.empty()) {
    throw std::invalid_argument("CsvWriter: the header has no columns");
  }
}

void CsvWriter::add_row(const std::vector<double>& row) {
  if (row.size() != header_.size()) {
    throw std::invalid_argument("CsvWriter: row " + std::to_string(rows_ + 1) +
                                " has " + std::to_string(row.size()) +
                                " values, the header has " +
                                std::to_string(header_.size()) + " columns");
  }
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i > 0) body_ += ',';
    body_ += format_number(row[i]);
  }
  body_ += '\n';
  ++rows_;
}

std::string CsvWriter::str() const { return csv_line(header_) + body_; }

void CsvWriter::write(const std::filesystem::path& path) const {
  write_file_atomic(path, str());
}

int CsvTable::column(std::string_view name) const {
  const auto it =
      std::find_if(header.begin(), header.end(), [name](const std::string& h) {
        return h == name || csv_column_name(h) == name;
      });
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

CsvTable parse_csv(std::string_view text) {
  CsvTable table;
  for (std::size_t i = 0, record = 1; i < text.size(); ++record) {
    std::vector<std::string> cells = record_at(text, i, record);
    if (record == 1) {
      table.header = std::move(cells);
    } else {
      table.rows.push_back(std::move(cells));
    }
  }
  return table;
}

std::optional<CsvTable> read_csv_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string text(std::istreambuf_iterator<char>(in), {});
  return parse_csv(text);
}

std::map<std::string, std::vector<double>> numeric_columns(
    const CsvTable& table, const std::vector<std::string>& names) {
  std::map<std::string, std::vector<double>> out;
  for (const std::string& name : names) {
    const int at = table.column(name);
    std::vector<double>& values = out[name];
    values.reserve(table.rows.size());
    for (const std::vector<std::string>& row : table.rows)
      values.push_back(at >= 0 && static_cast<std::size_t>(at) < row.size()
                           ? number_of(row[at])
                           : NAN);
  }
  return out;
}

}  // namespace rampart::compare
