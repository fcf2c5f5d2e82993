#include "scenes/field_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace semloc::scenes {
namespace {

std::string BoundText(Bound bound) {
  switch (bound) {
    case Bound::kAny:
      return "";
    case Bound::kPositive:
      return " > 0";
    case Bound::kNonNegative:
      return " >= 0";
    case Bound::kUnit:
      return " in [0, 1]";
  }
  return "";
}

std::string UnitText(const std::string& unit) { return unit.empty() ? "" : " (" + unit + ")"; }

bool InBound(double value, Bound bound) {
  switch (bound) {
    case Bound::kAny:
      return true;
    case Bound::kPositive:
      return value > 0.0;
    case Bound::kNonNegative:
      return value >= 0.0;
    case Bound::kUnit:
      return value >= 0.0 && value <= 1.0;
  }
  return false;
}

std::string CountWord(int count) {
  static const char* const kWords[] = {"zero", "one", "two", "three", "four"};
  return count >= 0 && count < 5 ? kWords[count] : std::to_string(count);
}

}  // namespace

std::string DescribeNumber(Bound bound, const std::string& unit) {
  return "a number" + BoundText(bound) + UnitText(unit);
}

std::string FormatNumber(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

std::optional<double> ParseYamlNumber(const std::string& text) {
  // YAML 1.2 core schema spellings of infinity and not-a-number.
  static const char* const kPositiveInfinity[] = {".inf",  ".Inf",  ".INF",
                                                  "+.inf", "+.Inf", "+.INF"};
  static const char* const kNegativeInfinity[] = {"-.inf", "-.Inf", "-.INF"};
  static const char* const kNotANumber[] = {".nan", ".NaN", ".NAN"};
  for (const char* s : kPositiveInfinity) {
    if (text == s) return std::numeric_limits<double>::infinity();
  }
  for (const char* s : kNegativeInfinity) {
    if (text == s) return -std::numeric_limits<double>::infinity();
  }
  for (const char* s : kNotANumber) {
    if (text == s) return std::numeric_limits<double>::quiet_NaN();
  }
  // from_chars also reads "inf", "nan" and hexadecimal digits, which YAML does not: allow only
  // decimal digits, sign, point and exponent.
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
               c == 'e' || c == 'E';
      })) {
    return std::nullopt;
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') ++begin;
  double value = 0.0;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || ptr != end) return std::nullopt;
  return value;
}

void FieldReader::Report(const TreeNode& node, const std::string& expected) {
  problems_.push_back(Problem{.file = node.source.file,
                              .line = node.source.line,
                              .key = node.key_path,
                              .value = node.FlowText(),
                              .expected = "expected " + expected});
}

void FieldReader::ReportKey(const TreeNode::Entry& entry, const std::string& expected) {
  problems_.push_back(Problem{.file = entry.key_source.file,
                              .line = entry.key_source.line,
                              .key = entry.value.key_path,
                              .value = entry.key,
                              .expected = "expected " + expected});
}

void FieldReader::ReportMissing(const TreeNode& map, const std::string& key,
                                const std::string& expected) {
  problems_.push_back(Problem{.file = map.source.file,
                              .line = map.source.line,
                              .key = map.key_path.empty() ? key : map.key_path + "." + key,
                              .expected = "missing; expected " + expected});
}

bool FieldReader::CheckMap(const TreeNode& node, const std::string& what,
                           const std::string& section, const std::vector<std::string>& known) {
  if (!node.IsMap()) {
    Report(node, what);
    return false;
  }
  for (const TreeNode::Entry& entry : node.entries) {
    if (std::find(known.begin(), known.end(), entry.key) != known.end()) continue;
    std::string names;
    for (const std::string& name : known) names += (names.empty() ? "" : ", ") + name;
    problems_.push_back(
        Problem{.file = entry.key_source.file,
                .line = entry.key_source.line,
                .key = entry.value.key_path,
                .expected = "unknown key; known keys of " + section + ": " + names});
  }
  return true;
}

const TreeNode* FieldReader::Get(const TreeNode& map, const std::string& key, bool required,
                                 const std::string& expected) {
  const TreeNode* value = map.Find(key);
  if (value == nullptr && required) ReportMissing(map, key, expected);
  return value;
}

std::optional<double> FieldReader::Number(const TreeNode& node, Bound bound,
                                          const std::string& unit) {
  const std::optional<double> value =
      node.IsScalar() && !node.quoted ? ParseYamlNumber(node.text) : std::nullopt;
  if (!value) {
    Report(node, DescribeNumber(bound, unit));
    return std::nullopt;
  }
  if (!std::isfinite(*value)) {
    Report(node, "a finite number" + BoundText(bound) + UnitText(unit));
    return std::nullopt;
  }
  if (!InBound(*value, bound)) {
    Report(node, DescribeNumber(bound, unit));
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> FieldReader::Integer(const TreeNode& node, std::int64_t min) {
  std::int64_t value = 0;
  bool ok = node.IsScalar() && !node.quoted && !node.text.empty();
  if (ok) {
    const char* end = node.text.data() + node.text.size();
    const auto [ptr, error] = std::from_chars(node.text.data(), end, value);
    ok = error == std::errc() && ptr == end && value >= min;
  }
  if (!ok) {
    Report(node, "a whole number >= " + std::to_string(min));
    return std::nullopt;
  }
  return value;
}

std::optional<std::uint64_t> FieldReader::Unsigned(const TreeNode& node) {
  std::uint64_t value = 0;
  bool ok = node.IsScalar() && !node.quoted && !node.text.empty() && node.text[0] != '-';
  if (ok) {
    const char* end = node.text.data() + node.text.size();
    const auto [ptr, error] = std::from_chars(node.text.data(), end, value);
    ok = error == std::errc() && ptr == end;
  }
  if (!ok) {
    Report(node, "a whole number >= 0");
    return std::nullopt;
  }
  return value;
}

std::optional<Eigen::VectorXd> FieldReader::Numbers(const TreeNode& node, int count, Bound bound,
                                                    const std::string& unit) {
  const std::string n = CountWord(count);
  if (!node.IsSequence() || static_cast<int>(node.items.size()) != count) {
    Report(node, "a list of " + n + " numbers" + UnitText(unit));
    return std::nullopt;
  }
  Eigen::VectorXd values(count);
  bool finite = true;
  bool in_bound = true;
  for (int i = 0; i < count; ++i) {
    const TreeNode& item = node.items[i];
    const std::optional<double> value =
        item.IsScalar() && !item.quoted ? ParseYamlNumber(item.text) : std::nullopt;
    if (!value || !std::isfinite(*value)) {
      finite = false;
    } else {
      values[i] = *value;
      in_bound = in_bound && InBound(*value, bound);
    }
  }
  if (!finite) {
    Report(node, n + " finite numbers" + BoundText(bound) + UnitText(unit));
    return std::nullopt;
  }
  if (!in_bound) {
    Report(node, n + " numbers" + BoundText(bound) + UnitText(unit));
    return std::nullopt;
  }
  return values;
}

std::optional<std::string> FieldReader::Text(const TreeNode& node, const std::string& what) {
  if (!node.IsScalar() || node.text.empty()) {
    Report(node, what);
    return std::nullopt;
  }
  return node.text;
}

std::optional<std::filesystem::path> FieldReader::Path(const TreeNode& node,
                                                       const std::string& what) {
  const std::optional<std::string> text = Text(node, what);
  if (!text) return std::nullopt;
  const std::filesystem::path path(*text);
  return (path.is_absolute() ? path : node.folder / path).lexically_normal();
}

}  // namespace semloc::scenes
