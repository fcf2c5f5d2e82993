#include "apps/flags.h"

#include <unistd.h>

#include <cmath>
#include <sstream>

#include "core/angles.h"
#include "harness/shipped_data.h"

namespace semloc::cli {
namespace {

// Splits "Name.field = value: expected" (or "Name.field: expected") into its parts.
bool SplitViolation(const std::string& line, std::string& name, std::string& value,
                    std::string& expected) {
  const size_t equals = line.find(" = ");
  const size_t colon = line.find(": ", equals == std::string::npos ? 0 : equals);
  if (colon == std::string::npos) return false;
  if (equals != std::string::npos && equals < colon) {
    name = line.substr(0, equals);
    value = line.substr(equals + 3, colon - equals - 3);
  } else {
    name = line.substr(0, colon);
    value.clear();
  }
  expected = line.substr(colon + 2);
  return true;
}

}  // namespace

Pose2 ParsePose(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::stringstream stream(text);
  bool ok = true;
  for (std::string item; std::getline(stream, item, ',');) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
      if (used != item.size()) ok = false;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || values.size() != 3 || !std::isfinite(values[0]) || !std::isfinite(values[1]) ||
      !std::isfinite(values[2])) {
    throw InputError(Problem{.key = flag,
                             .value = text,
                             .expected = "expected X,Y,YAW_DEG: three finite numbers (metres, "
                                         "metres, degrees), e.g. 10,20,90"});
  }
  return {values[0], values[1], WrapAngle(DegToRad(values[2]))};
}

std::vector<Problem> ProblemsNamingFlags(const std::string& violations,
                                         const std::map<std::string, std::string>& flags) {
  std::vector<Problem> problems;
  std::istringstream lines(violations);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    std::string name, value, expected;
    const auto flag = SplitViolation(line, name, value, expected) ? flags.find(name) : flags.end();
    if (flag == flags.end()) {
      problems.push_back(Problem{.expected = line});
    } else {
      problems.push_back(Problem{.key = flag->second, .value = value, .expected = expected});
    }
  }
  return problems;
}

void RethrowNamingFlags(const InputError& error, const std::map<std::string, std::string>& flags) {
  std::vector<Problem> problems;
  for (Problem problem : error.problems()) {
    if (const auto flag = flags.find(problem.key); flag != flags.end()) {
      problem.key = flag->second;
      problems.push_back(std::move(problem));
    } else if (problem.key.empty() && problem.file.empty()) {
      for (Problem& p : ProblemsNamingFlags(problem.expected, flags)) {
        problems.push_back(std::move(p));
      }
    } else {
      problems.push_back(std::move(problem));
    }
  }
  throw InputError(std::move(problems));
}

void ThrowIfAny(std::vector<Problem> problems) {
  if (!problems.empty()) throw InputError(std::move(problems));
}

bool StderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

std::function<void(int, int)> ProgressBar(std::ostream& err, const std::string& unit) {
  if (!StderrIsTerminal()) {
    // A log gets a line at each tenth of the work, so a long job shows it is moving without
    // filling the log.
    return [&err, unit, last_tenth = -1](int done, int total) mutable {
      const int tenth = total > 0 ? done * 10 / total : 10;
      if (tenth == last_tenth && done != total) return;
      last_tenth = tenth;
      err << done << "/" << total << " " << unit << "\n" << std::flush;
    };
  }
  return [&err, unit](int done, int total) {
    constexpr int kWidth = 30;
    const int filled = total > 0 ? done * kWidth / total : kWidth;
    err << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done
        << "/" << total << " " << unit << (done == total ? "\n" : "") << std::flush;
  };
}

std::filesystem::path DefaultScene() { return harness::ShippedStation(); }

}  // namespace semloc::cli
