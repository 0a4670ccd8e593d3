// The CLI verbs (docs/CLI.md). Each verb lives in its own file under editor/cli and
// registers itself with a static GEOTEXT_VERB; main() dispatches on the first argument.
#pragma once

#include <string>
#include <vector>

#include "editor/cli/args.h"

namespace geotext::cli {

struct Verb {
  std::string name;     // first word on the command line, e.g. "info"
  std::string summary;  // one line for the usage listing
  std::string help;     // full text printed by `geotext NAME --help`
  int (*run)(Args& args);  // returns the exit code; throws InputError on bad input
};

std::vector<Verb>& verb_registry();

struct VerbRegistrar {
  explicit VerbRegistrar(Verb verb) { verb_registry().push_back(std::move(verb)); }
};

}  // namespace geotext::cli

#define GEOTEXT_VERB_CONCAT2(a, b) a##b
#define GEOTEXT_VERB_CONCAT(a, b) GEOTEXT_VERB_CONCAT2(a, b)
#define GEOTEXT_VERB(...) \
  static ::geotext::cli::VerbRegistrar GEOTEXT_VERB_CONCAT(geotext_verb_, __LINE__)({__VA_ARGS__})
