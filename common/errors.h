#pragma once
// The two failure kinds every layer reports. The command line maps them to exit codes:
// InputError -> 2 (bad input or usage), RuntimeFailure -> 3 (SUMO died, I/O error).
// Both messages are one line that names the file, key or object and what was expected.

#include <stdexcept>
#include <string>

namespace ft {

/// Bad user input: a config value, a missing file, a malformed net or checkpoint.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure while running with valid input: SUMO died, a write failed.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws InputError "key: expected ..., got value" unless ok: the configs' range checks.
inline void CheckKey(bool ok, const std::string& key, const std::string& expected, double got) {
  if (!ok) throw InputError(key + ": expected " + expected + ", got " + std::to_string(got));
}

}  // namespace ft
