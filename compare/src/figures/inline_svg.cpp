#include "figures/inline_svg.hpp"

#include <set>
#include <string_view>

namespace rampart::compare {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\n' || c == '\t' || c == '\r';
}

// The values of the id="..." attributes in `s`.
std::set<std::string, std::less<>> defined_ids(std::string_view s) {
  std::set<std::string, std::less<>> ids;
  for (std::size_t at = s.find("id=\""); at != std::string_view::npos;
       at = s.find("id=\"", at + 4)) {
    if (at == 0 || !is_space(s[at - 1])) continue;
    const std::size_t from = at + 4, to = s.find('"', from);
    if (to == std::string_view::npos) break;
    ids.emplace(s.substr(from, to - from));
  }
  return ids;
}

}  // namespace

std::string inline_svg(const std::string& svg, const std::string& prefix) {
  const std::size_t start = svg.find("<svg");
  if (start == std::string::npos) return {};
  const std::string_view s = std::string_view(svg).substr(start);
  const auto ids = defined_ids(s);
  std::string out;
  out.reserve(s.size() + 64 * ids.size());
  std::size_t copied = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    // A definition, id="name", or a reference, "#name" or (#name.
    std::size_t name_at;
    char end;
    if (s.compare(i, 4, "id=\"") == 0 && i > 0 && is_space(s[i - 1])) {
      name_at = i + 4;
      end = '"';
    } else if (s[i] == '#' && i > 0 && (s[i - 1] == '"' || s[i - 1] == '(')) {
      name_at = i + 1;
      end = s[i - 1] == '"' ? '"' : ')';
    } else {
      continue;
    }
    const std::size_t name_end = s.find(end, name_at);
    if (name_end == std::string_view::npos) break;
    if (!ids.count(s.substr(name_at, name_end - name_at))) continue;
    out.append(s.substr(copied, name_at - copied));
    out += prefix;
    out += '-';
    copied = name_at;
    i = name_end;
  }
  out.append(s.substr(copied));
  return out;
}

}  // namespace rampart::compare
