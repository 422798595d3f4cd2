#pragma once
// Two kinds of failure: InputError is the user's (a bad file, a bad value, a script that
// throws); LogicError is ours (a broken invariant). Both carry a context chain that each layer
// extends ("robot fb3 / behavior assemble / state approach: ...").
#include <cstddef>
#include <stdexcept>
#include <string>

namespace swarmanoid {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  // Defined in errors.cpp: the type's vtable and type information live in the common library
  // only, so an exception thrown inside a plugin stays valid wherever it is caught.
  ~Error() override;
};

// The user's mistake: bad input, a controller that throws, a missing plugin.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message) {}
  ~InputError() override;
};

// Our mistake: something that should never happen whatever the input.
class LogicError : public Error {
 public:
  explicit LogicError(const std::string& message) : Error(message) {}
  ~LogicError() override;
};

// Rethrows the current exception with `context` prepended, keeping its kind.
[[noreturn]] void RethrowWithContext(const std::string& context);

// `message` with every quoted run ("...", '...', <...>) longer than `max_run` characters cut to
// its start and "... (N characters)": a 100 MB attribute value is not echoed to the terminal.
std::string CutQuotedValues(const std::string& message, std::size_t max_run = 200);

}  // namespace swarmanoid
