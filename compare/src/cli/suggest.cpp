#include "cli/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

#include "cli/command_names.hpp"

namespace rampart::cli {
namespace {

// Optimal string alignment distance.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1,
                                          std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

bool looks_like_option(const std::string& t) {
  auto letter = [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0;
  };
  if (t.size() >= 2 && t[0] == '-' && letter(t[1])) return true;
  return t.size() >= 3 && t[0] == '-' && t[1] == '-' && letter(t[2]);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

std::vector<std::string> nearest_names(
    const std::string& name, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    // A prefix ("wal" for "wall"), or a longer name sharing all but the
    // name's last letter ("--seeds" for "--seed-kind"), ranks as a
    // distance-1 match.
    std::size_t common = 0;
    while (common < name.size() && common < c.size() &&
           name[common] == c[common])
      ++common;
    const bool prefix = (name.size() >= 2 && common == name.size()) ||
                        (name.size() >= 5 && common + 1 == name.size() &&
                         c.size() > name.size());
    const std::size_t d = prefix ? 1 : edit_distance(name, c);
    if (prefix || d <= limit) scored.push_back({d, c});
  }
  std::stable_sort(
      scored.begin(), scored.end(),
      [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& s : scored) {
    if (out.size() == 3) break;
    if (std::find(out.begin(), out.end(), s.second) == out.end())
      out.push_back(s.second);
  }
  return out;
}

std::optional<std::string> unknown_name(const CLI::App& root, int argc,
                                        const char* const* argv) {
  const CLI::App* app = &root;
  std::string path = root.get_name().empty() ? "rampart" : root.get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i];
    if (token == "--") break;
    if (looks_like_option(token)) {
      const std::string name = token.substr(0, token.find('='));
      // An option of the command, or of a parent (every command passes
      // options up: --quiet belongs to the root).
      const CLI::Option* option = nullptr;
      for (const CLI::App* a = app; a != nullptr && option == nullptr;
           a = a->get_parent())
        option = a->get_option_no_throw(name);
      if (option == nullptr) {
        const std::vector<std::string> near =
            nearest_names(name, option_names(*app, true));
        std::string message = path + ": unknown option " + name;
        message += near.empty() ? " (" + path + " --help lists them)"
                                : "; did you mean " + joined(near) + "?";
        return message;
      }
      // Its value is the next token unless given with '='.
      if (token.find('=') == std::string::npos &&
          option->get_items_expected_max() > 0 && i + 1 < argc &&
          !looks_like_option(argv[i + 1]))
        ++i;
      continue;
    }
    const std::vector<std::string> subs = subcommand_names(*app);
    if (subs.empty()) continue;  // a positional argument of a command
    const CLI::App* sub = nullptr;
    for (const CLI::App* s : app->get_subcommands({}))
      if (s->check_name(token)) sub = s;
    if (sub == nullptr) {
      const std::vector<std::string> near = nearest_names(token, subs);
      std::string message = path + ": unknown command '" + token + "'";
      message += near.empty() ? "; the commands are " + joined(subs)
                              : "; did you mean " + joined(near) + "?";
      return message;
    }
    app = sub;
    path += " " + token;
  }
  return std::nullopt;
}

}  // namespace rampart::cli
