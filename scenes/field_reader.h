#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "scenes/yaml_tree.h"

namespace semloc::scenes {

// The range a number must lie in.
enum class Bound {
  kAny,          // any finite number.
  kPositive,     // > 0.
  kNonNegative,  // >= 0.
  kUnit,         // in [0, 1].
};

// Typed access to TreeNode values that never throws: every value that does not fit is
// reported as a Problem (file:line, key path, value as written, what was expected) and the
// caller keeps its default, so one pass finds all problems of a scene.
class FieldReader {
 public:
  explicit FieldReader(std::vector<Problem>& problems) : problems_(problems) {}

  // Reports `node` with what was expected instead ("expected ..." is prepended).
  void Report(const TreeNode& node, const std::string& expected);
  // Reports a problem with a map key itself (the key is the value as written).
  void ReportKey(const TreeNode::Entry& entry, const std::string& expected);
  // Reports a missing required `key` of `map`.
  void ReportMissing(const TreeNode& map, const std::string& key, const std::string& expected);

  // True if `node` is a map; reports it otherwise (as "expected <what>") and each key not in
  // `known` ("unknown key; known keys of <section>: ...").
  bool CheckMap(const TreeNode& node, const std::string& what, const std::string& section,
                const std::vector<std::string>& known);

  // The value of `key` in `map`, reporting it missing when `required` (with `expected`).
  const TreeNode* Get(const TreeNode& map, const std::string& key, bool required = false,
                      const std::string& expected = "");

  // A finite number within `bound`; `unit` ("metres", "degrees", "" for none) is named in
  // the message.
  std::optional<double> Number(const TreeNode& node, Bound bound, const std::string& unit);
  // A whole number >= `min`.
  std::optional<std::int64_t> Integer(const TreeNode& node, std::int64_t min);
  // A whole number in [0, 2^64).
  std::optional<std::uint64_t> Unsigned(const TreeNode& node);
  // A list of exactly `count` finite numbers, each within `bound`.
  std::optional<Eigen::VectorXd> Numbers(const TreeNode& node, int count, Bound bound,
                                         const std::string& unit);
  // A non-empty text value.
  std::optional<std::string> Text(const TreeNode& node, const std::string& what);
  // One of `choices` (written text, value).
  template <typename T>
  std::optional<T> Choice(const TreeNode& node,
                          const std::vector<std::pair<std::string, T>>& choices) {
    if (node.IsScalar()) {
      for (const auto& [text, value] : choices) {
        if (node.text == text) return value;
      }
    }
    std::string names;
    for (std::size_t i = 0; i < choices.size(); ++i) {
      names += (i == 0 ? "" : (i + 1 == choices.size() ? " or " : ", ")) + choices[i].first;
    }
    Report(node, names);
    return std::nullopt;
  }
  // A file path, made absolute against the folder of the file that wrote it.
  std::optional<std::filesystem::path> Path(const TreeNode& node, const std::string& what);

  std::size_t NumProblems() const { return problems_.size(); }

 private:
  std::vector<Problem>& problems_;
};

// "a number > 0 (metres)" style description of a bound, used in messages.
std::string DescribeNumber(Bound bound, const std::string& unit);

// The shortest decimal text that reads back as exactly `value` ("1.6", "-0.25", "1e+20").
std::string FormatNumber(double value);

// The number a YAML plain scalar denotes (including .inf, -.inf, .nan), or nullopt.
std::optional<double> ParseYamlNumber(const std::string& text);

}  // namespace semloc::scenes
