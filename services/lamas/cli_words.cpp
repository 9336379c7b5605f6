#include "services/lamas/cli_words.hpp"

#include <algorithm>

namespace lamas {
namespace {

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The long flags `app` takes, as "--name".
std::vector<std::string> FlagsOf(const CLI::App& app) {
  std::vector<std::string> flags;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& name : option->get_lnames()) flags.push_back("--" + name);
  }
  return flags;
}

// The subcommand the command line went into (the deepest parsed one).
const CLI::App* Selected(const CLI::App& app) {
  const CLI::App* at = &app;
  for (;;) {
    const auto parsed = at->get_subcommands();
    if (parsed.empty()) return at;
    at = parsed.front();
  }
}

}  // namespace

std::string Nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = EditDistance(word, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string ParseErrorLine(const CLI::App& app, const CLI::ParseError& error) {
  const CLI::App* command = Selected(app);
  const std::string where = command == &app ? app.get_name() : app.get_name() + " " + command->get_name();
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    std::vector<std::string> extras = command->remaining();
    if (command != &app) {
      const std::vector<std::string> top = app.remaining();
      extras.insert(extras.end(), top.begin(), top.end());
    }
    for (const std::string& extra : extras) {
      if (extra.rfind("-", 0) != 0) continue;
      const std::string flag = extra.substr(0, extra.find('='));
      const std::string near = Nearest(flag, FlagsOf(*command));
      return where + ": unknown flag " + flag + (near.empty() ? "" : " (did you mean " + near + "?)") +
             " (see " + where + " --help)";
    }
    std::string words;
    for (const std::string& extra : extras) words += (words.empty() ? "" : " ") + extra;
    return where + ": unexpected argument " + words + " (see " + where + " --help)";
  }
  std::string message = error.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr) {
    // CLI11 writes "--flag: At Most 1 required but received 2" for a flag given twice.
    const std::string twice = ": At Most 1 required but received ";
    if (const auto at = message.find(twice); at != std::string::npos) {
      return where + ": " + message.substr(0, at) + " given " + message.substr(at + twice.size()) +
             " times; give it once";
    }
  }
  if (dynamic_cast<const CLI::ValidationError*>(&error) != nullptr) {
    // CLI11 writes "--flag: <what the validator said>".
    if (const auto colon = message.find(": "); colon != std::string::npos) message.replace(colon, 2, " ");
  }
  return where + ": " + message;
}

}  // namespace lamas
