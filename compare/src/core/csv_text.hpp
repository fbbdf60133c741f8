// Text cells of CSV tables (RFC 4180 quoting). Private to compare/.
#pragma once

#include <string>
#include <vector>

namespace rampart::compare {

// `s` as one CSV cell: quoted (inner quotes doubled) when it holds a
// comma, a quote or a line break.
inline std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

// The cells as one '\n'-terminated CSV line.
inline std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k) line += ',';
    line += csv_cell(cells[k]);
  }
  return line + "\n";
}

}  // namespace rampart::compare
