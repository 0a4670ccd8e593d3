// The `geotext` executable: CLI verbs (docs/CLI.md) and, with no verb, the editor.
// This is the one place that catches input errors: it prints one line and exits 1.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "editor/cli/verb.h"
#if GEOTEXT_WITH_EDITOR
#include "editor/gui/run_editor.h"
#endif

namespace {

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: geotext [PROJECT.json | MESH]       open the editor (no argument: the bundled bunny)\n"
               "       geotext --screenshot OUT.png [--size WxH] [--crease DEG] [PROJECT.json | MESH]\n"
               "       geotext VERB [options]              run a command-line verb\n\nverbs:\n");
  auto verbs = geotext::cli::verb_registry();
  std::sort(verbs.begin(), verbs.end(), [](auto& a, auto& b) { return a.name < b.name; });
  for (const auto& v : verbs) std::fprintf(out, "  %-10s %s\n", v.name.c_str(), v.summary.c_str());
  std::fprintf(out, "\n`geotext VERB --help` describes each verb.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> tokens(argv + 1, argv + argc);
  if (!tokens.empty() && (tokens[0] == "--help" || tokens[0] == "-h" || tokens[0] == "help")) {
    print_usage(stdout);
    return 0;
  }
  const geotext::cli::Verb* verb = nullptr;
  if (!tokens.empty())
    for (const auto& v : geotext::cli::verb_registry())
      if (v.name == tokens[0]) verb = &v;

  std::string where = verb ? "geotext " + verb->name : "geotext";
  try {
    if (!verb) {
      if (!tokens.empty() && tokens[0].rfind("--", 0) != 0 && tokens.size() == 1 &&
          tokens[0].find('.') == std::string::npos) {
        std::fprintf(stderr, "geotext: unknown verb '%s'\n\n", tokens[0].c_str());
        print_usage(stderr);
        return 1;
      }
#if GEOTEXT_WITH_EDITOR
      return geotext::gui::run_editor(tokens);
#else
      throw geotext::InputError(
          "this geotext was built without the editor (GEOTEXT_BUILD_EDITOR=OFF): run a verb "
          "(`geotext --help` lists them) or rebuild with -DGEOTEXT_BUILD_EDITOR=ON");
#endif
    }
    geotext::cli::Args args(verb->name, {tokens.begin() + 1, tokens.end()});
    if (args.help_requested()) {
      std::printf("%s\n", verb->help.c_str());
      return 0;
    }
    return verb->run(args);
  } catch (const geotext::InputError& e) {
    // Verbs and their argument parser name themselves ("emboss: ..."); the line already
    // starts with "geotext emboss: ", so that is said once.
    std::string message = e.what();
    if (verb && message.rfind(verb->name + ": ", 0) == 0) message.erase(0, verb->name.size() + 2);
    std::fprintf(stderr, "%s: %s\n", where.c_str(), message.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", where.c_str(), e.what());
    return 2;
  }
}
