// CSV tables (RFC 4180), written and read in one place: the quoting of
// cells and lines every table uses, the numeric table of a run's series
// (series.csv, imc.csv) and a reader of what they write.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rampart::compare {

// `text` as one CSV cell: quoted (inner quotes doubled) when it holds a
// comma, a quote or a line break (CR or LF), as it is otherwise.
std::string csv_cell(const std::string& text);

// The cells as one '\n'-terminated CSV line.
std::string csv_line(const std::vector<std::string>& cells);

// A numeric table with a fixed header. Rows are formatted as they arrive so
// long series do not keep doubles and text twice.
class CsvWriter {
 public:
  // Throws std::invalid_argument on an empty header.
  explicit CsvWriter(std::vector<std::string> header);

  // Throws std::invalid_argument if row.size() != columns().
  void add_row(const std::vector<double>& row);

  std::size_t columns() const { return header_.size(); }
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& header() const { return header_; }

  // The whole table: header line then one line per row, '\n' terminated;
  // numbers as format_number writes them.
  std::string str() const;
  // Atomically, as write_file_atomic.
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> header_;
  std::string body_;
  std::size_t rows_ = 0;
};

// A table as read: the first record is the header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as it was read

  // The index of the header cell `name`, or -1 when there is none.
  int column(std::string_view name) const;
};

// Parses RFC 4180 text: cells separated by commas, records by LF or CRLF;
// a quoted cell may hold commas, line breaks and doubled quotes. A final
// line break does not start a record. Throws std::invalid_argument (naming
// the record) on a quote left open or text after a closing quote.
CsvTable parse_csv(std::string_view text);

// The table in a file; nullopt when it cannot be opened. Throws as
// parse_csv.
std::optional<CsvTable> read_csv_file(const std::filesystem::path& path);

// Each named column as numbers, one per row: NaN where the column is
// missing, the row is too short or the cell is not a number from its first
// character to its last ("nan", "inf" and "-inf" read as format_number
// writes them).
std::map<std::string, std::vector<double>> numeric_columns(
    const CsvTable& table, const std::vector<std::string>& names);

}  // namespace rampart::compare
