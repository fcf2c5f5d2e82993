#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace semloc {

// Where and why one input was rejected. Every field but `expected` may be empty.
// Formats as "file:line: key = value: expected" (parts that are empty are left out).
struct Problem {
  std::string file;      // path as the user gave it (or resolved), "" if not from a file.
  int line = 0;          // 1-based line in `file`; 0 if unknown.
  std::string key;       // dotted key or flag, e.g. "objects[3].xyz" or "--width".
  std::string value;     // the offending value as text.
  std::string expected;  // what was wanted, e.g. "three finite numbers (metres)".

  std::string ToString() const;
};

// The one error type for bad input (files, keys, flags, values) raised at API and I/O
// boundaries. Carries every problem found in one input so a user fixes them in one go.
// The command line maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  explicit InputError(Problem problem);
  // A problem without file context, e.g. "ParticleFilterOptions.num_particles = 0: must be > 0".
  explicit InputError(const std::string& message);

  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// Throws InputError with one problem per non-empty line of `violations` (the output of an
// options struct's Validate()), prefixed by `context` when it is not empty. No-op if empty.
void ThrowIfInvalid(const std::string& violations, const std::string& context = "");

// "cannot write PATH", with the system's reason when `error` (an errno value taken right after
// the failed write) has one: "cannot write out/x.png: No space left on device".
std::string CannotWrite(const std::string& path, int error);

}  // namespace semloc
