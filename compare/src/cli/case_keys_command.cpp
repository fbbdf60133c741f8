// rampart case keys [PREFIX] [--json | --markdown]: every case key the
// schema knows, with its type, default, unit, rule and description, as a
// listing, as JSON or as the Markdown table of docs/case-keys.md; PREFIX
// keeps the keys that start with it ("wall", "dem.dt").
// Writes no files. The schema (rampart/compare/case/case_schema.hpp) is
// the one source: the loader, the resolved case and this listing all read
// it.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "cli/commands.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::cli {
namespace {

namespace rc = rampart::compare;

struct KeysArgs {
  std::string prefix;
  bool json = false;
  bool markdown = false;
};

// A Markdown table cell: a '|' would end the cell, a newline the row.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else {
      out += c == '\n' ? ' ' : c;
    }
  }
  return out;
}

void print_markdown(const nlohmann::json& all) {
  std::printf("| key | type | default | unit | rule | description |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const nlohmann::json& k : all) {
    std::string row = "|";
    for (const char* field :
         {"key", "type", "default", "unit", "rule", "description"}) {
      const std::string& text = k[field].get_ref<const std::string&>();
      const bool code = std::string_view(field) == "key" ||
                        std::string_view(field) == "default";
      const char* quote = code ? "`" : "";
      row.append(" ").append(quote).append(cell(text)).append(quote);
      row.append(" |");
    }
    std::printf("%s\n", row.c_str());
  }
}

const char* type_name(rc::FieldType t) {
  switch (t) {
    case rc::FieldType::kBool:
      return "bool";
    case rc::FieldType::kInt:
      return "integer";
    case rc::FieldType::kDouble:
      return "number";
    case rc::FieldType::kString:
      return "string";
    case rc::FieldType::kDoubles:
      return "list of numbers";
    case rc::FieldType::kSelection:
      return "bool or list of numbers";
  }
  return "";
}

bool selected(const rc::FieldSpec& f, const std::string& prefix) {
  return std::string_view(f.key).substr(0, prefix.size()) == prefix;
}

void run_keys(const KeysArgs& a) {
  nlohmann::json all = nlohmann::json::array();
  for (const rc::FieldSpec& f : rc::case_schema()) {
    if (!selected(f, a.prefix)) continue;
    const std::string rule = f.rule.describe();
    all.push_back({{"key", std::string(f.key)},
                   {"type", type_name(f.type())},
                   {"default", rc::to_toml_literal(f.default_value)},
                   {"unit", std::string(f.unit())},
                   {"rule", rule},
                   {"description", std::string(f.description())}});
  }
  if (all.empty())
    throw compare::InputError(
        "PREFIX = '" + a.prefix + "': no case key starts with it", "PREFIX");
  if (a.json) {
    std::cout << all.dump(2) << "\n";
    return;
  }
  if (a.markdown) {
    print_markdown(all);
    return;
  }
  for (const nlohmann::json& k : all) {
    auto text = [&k](const char* field) -> const std::string& {
      return k[field].get_ref<const std::string&>();
    };
    std::printf("%s  (%s, default %s%s%s)\n", text("key").c_str(),
                text("type").c_str(), text("default").c_str(),
                text("unit").empty() ? "" : ", unit ", text("unit").c_str());
    for (const char* line : {"rule", "description"})
      if (!text(line).empty()) std::printf("    %s\n", text(line).c_str());
  }
}

}  // namespace

Command add_case_keys_command(CLI::App& parent) {
  auto a = std::make_shared<KeysArgs>();
  CLI::App* keys = parent.add_subcommand(
      "keys",
      "every case key with its type, default, unit, rule and description");
  keys->add_option("PREFIX", a->prefix,
                   "only the keys that start with it, e.g. wall or dem.dt");
  CLI::Option* json =
      keys->add_flag("--json", a->json, "print JSON instead of a listing");
  keys->add_flag("--markdown", a->markdown,
                 "print the Markdown table of docs/case-keys.md")
      ->excludes(json);
  return {keys, [] { return std::nullopt; }, [a] { run_keys(*a); }, {}};
}

}  // namespace rampart::cli
