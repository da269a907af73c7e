#include "parse_error.h"

#include <algorithm>

#include "flange/formats/text_fields.h"

namespace flange::cli {

namespace {

// The deepest command the user named ("flange pair", "flange plot results").
const CLI::App* DeepestCommand(const CLI::App& root, std::string* path) {
  const CLI::App* app = &root;
  for (;;) {
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : app->get_subcommands([](const CLI::App* a) { return !a->get_name().empty(); }))
      if (sub->parsed()) next = sub;
    if (!next) return app;
    *path += " " + next->get_name();
    app = next;
  }
}

// Every option spelling of a command, its option groups' too ("--output",
// "--out", "-o"), each with the option's first long name, which is the one
// to suggest ("--output" for "--outt").
void OptionNames(const CLI::App& app, std::vector<std::string>* names, std::vector<std::string>* primary) {
  for (const CLI::Option* o : app.get_options()) {
    const std::string first = o->get_lnames().empty() ? "" : "--" + o->get_lnames().front();
    for (const std::string& l : o->get_lnames()) names->push_back("--" + l), primary->push_back(first);
    for (const std::string& s : o->get_snames()) names->push_back("-" + s), primary->push_back(first);
  }
  for (const CLI::App* group : app.get_subcommands([](const CLI::App* a) { return a->get_name().empty(); }))
    OptionNames(*group, names, primary);
}

}  // namespace

std::string ParseErrorLine(const std::string& program, const CLI::App& root, const CLI::ParseError& e,
                           const std::vector<std::string>& args) {
  std::string path = program;
  const CLI::App* app = DeepestCommand(root, &path);
  std::string what = e.what();
  std::string hint;
  {
    // a misspelt option (or, where a command is expected, a misspelt command)
    std::vector<std::string> extras = app->remaining();
    if (extras.empty()) extras = root.remaining();
    // a misspelt command at the top ("flange pari") leaves no extras
    if (extras.empty() && app == &root && !args.empty()) extras = {args.front()};
    for (const std::string& extra : extras) {
      const std::string word = extra.substr(0, extra.find('='));
      std::vector<std::string> names, primary;
      if (word.rfind("-", 0) == 0) {
        OptionNames(*app, &names, &primary);
      } else {
        for (const CLI::App* sub : app->get_subcommands([](const CLI::App* a) { return !a->get_name().empty(); }))
          names.push_back(sub->get_name());
        primary = names;
      }
      const std::string near = ClosestWord(word, names);
      if (near.empty() || near == word) continue;
      const std::size_t i = static_cast<std::size_t>(std::find(names.begin(), names.end(), near) - names.begin());
      hint = "; did you mean " + (primary[i].empty() ? near : primary[i]) + " for " + word + "?";
      break;
    }
  }
  const std::string command = path.size() > program.size() ? path.substr(program.size() + 1) + ": " : "";
  return program + ": <command line>: " + command + what + hint + " (see " + path + " --help)";
}

}  // namespace flange::cli
