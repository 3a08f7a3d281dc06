#include "usage_errors.hpp"

#include <vector>

#include "parkstack/core/closest_name.hpp"

namespace parkstack::app {

namespace {

std::vector<const CLI::App*> subcommands_of(const CLI::App& app) {
  std::vector<const CLI::App*> out;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) out.push_back(sub);
  return out;
}

}  // namespace

std::string unknown_subcommand_text(const CLI::App& app, const std::string& word) {
  std::string all;
  std::vector<std::string> names;
  for (const CLI::App* sub : subcommands_of(app)) {
    all += (all.empty() ? "" : ", ") + sub->get_name();
    names.push_back(sub->get_name());
  }
  // Suggest only a name at most two edits away.
  if (const auto best = core::closest_name(word, names)) return "unknown subcommand '" + word + "': did you mean '" + *best + "'?";
  return "unknown subcommand '" + word + "' (the subcommands: " + all + ")";
}

std::string parse_error_text(const CLI::App& app, const CLI::ParseError& error, const std::vector<std::string>& args) {
  if (!dynamic_cast<const CLI::ExtrasError*>(&error) || args.empty()) return error.what();
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : subcommands_of(app))
    if (sub->get_name() == args[0]) command = sub;
  if (!command) return error.what();
  // The first flag the subcommand does not take: which subcommands do?
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (!args[i].starts_with("--")) continue;
    const std::string flag = args[i].substr(0, args[i].find('='));
    if (command->get_option_no_throw(flag)) continue;
    std::vector<std::string> takers;
    for (const CLI::App* sub : subcommands_of(app))
      if (sub != command && sub->get_option_no_throw(flag)) takers.push_back(sub->get_name());
    std::string text = flag + " is not an option of " + command->get_name();
    if (takers.empty()) return text;
    text += " (";
    for (std::size_t k = 0; k < takers.size(); ++k) text += (k == 0 ? "" : k + 1 == takers.size() ? " and " : ", ") + takers[k];
    return text + (takers.size() == 1 ? " takes it)" : " take it)");
  }
  return error.what();
}

}  // namespace parkstack::app
