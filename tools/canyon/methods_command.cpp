// canyon methods: the method registry as a table, the same table the README carries (a test compares them).
#include <cstdio>
#include <string>

#include "core/registration/methods.hpp"
#include "tools/canyon/commands.hpp"

namespace canyon::cli {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::string methods_markdown() {
  std::string out = "| method | paper row (Table 1) | what it is | backends |\n|---|---|---|---|\n";
  for (const auto& m : registered_methods()) {
    out += "| `" + m.name + "` | " + m.paper_row + " | " + m.description + " | " + joined(m.backends) + " |\n";
  }
  return out;
}

Command add_methods_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("methods", "list the registered methods (a Markdown table)");
  return [sub] {
    (void)sub;
    std::fputs(methods_markdown().c_str(), stdout);
    return 0;
  };
}

}  // namespace canyon::cli
