#include "core/error.h"

#include <cstring>
#include <sstream>

namespace semloc {
namespace {

std::string JoinProblems(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& problem : problems) {
    if (!text.empty()) text += '\n';
    text += problem.ToString();
  }
  return text;
}

}  // namespace

std::string Problem::ToString() const {
  // A stream rather than chained `+` on temporaries: GCC 12 misreads those as overlapping
  // copies (-Wrestrict) when inlined.
  std::ostringstream text;
  if (!file.empty()) {
    text << file;
    if (line > 0) text << ":" << line;
    text << ": ";
  }
  if (!key.empty()) {
    text << key;
    if (!value.empty()) text << " = " << value;
    text << ": ";
  } else if (!value.empty()) {
    text << value << ": ";
  }
  text << expected;
  return text.str();
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(JoinProblems(problems)), problems_(std::move(problems)) {}

InputError::InputError(Problem problem) : InputError(std::vector<Problem>{std::move(problem)}) {}

InputError::InputError(const std::string& message) : InputError(Problem{.expected = message}) {}

void ThrowIfInvalid(const std::string& violations, const std::string& context) {
  if (violations.empty()) return;
  std::vector<Problem> problems;
  std::istringstream lines(violations);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    problems.push_back(Problem{.file = context, .expected = line});
  }
  throw InputError(std::move(problems));
}

std::string CannotWrite(const std::string& path, int error) {
  return "cannot write " + path + (error != 0 ? ": " + std::string(std::strerror(error)) : "");
}

}  // namespace semloc
