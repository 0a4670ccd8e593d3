// The three tiers of failure (docs/ARCHITECTURE.md, "Errors"): a bug throws AssertionError
// via GEOTEXT_ASSERT (on in every build type); bad input throws one of the InputError family
// with a message that says what and where; expected outcomes are data in Result structs,
// never thrown.
#pragma once

#include <atomic>
#include <exception>
#include <stdexcept>
#include <string>

namespace geotext {

struct AssertionError : std::logic_error {
  using std::logic_error::logic_error;
};

// Bad input from the user: a curve off the surface, an unknown flag, a bad value.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// A file that cannot be read or written, or whose contents are malformed.
struct IoError : InputError {
  using InputError::InputError;
};
// A font that cannot be found or loaded, or a glyph it lacks.
struct FontError : InputError {
  using InputError::InputError;
};
// A mesh whose connectivity does not allow the operation (non-manifold under the text...).
struct TopologyError : InputError {
  using InputError::InputError;
};

// A long run stopped because its caller asked it to (PipelineOptions::cancel): neither bad
// input nor a bug, so it is not an InputError; whoever set the flag expects it and drops
// the run. Nothing the run was building is returned.
struct Cancelled : std::exception {
  const char* what() const noexcept override { return "cancelled"; }
};
// The cooperative check long runs make between their steps: throws Cancelled once *flag
// is true. A null flag never cancels. Relaxed is enough: the flag carries no data.
inline void throw_if_cancelled(const std::atomic<bool>* flag) {
  if (flag && flag->load(std::memory_order_relaxed)) throw Cancelled();
}

[[noreturn]] void assertion_failed(const char* cond, const char* file, int line,
                                   const std::string& msg);

}  // namespace geotext

#define GEOTEXT_ASSERT(cond, msg)                                         \
  do {                                                                    \
    if (!(cond)) ::geotext::assertion_failed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
