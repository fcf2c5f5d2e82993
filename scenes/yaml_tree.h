#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenes/scene.h"

namespace semloc::scenes {

// A YAML document copied out of yaml-cpp into plain values that remember, node by node, which
// file and line they came from. Include merging mixes nodes of several files in one tree, and
// every error message must still name the file and line where the offending text is written.
struct TreeNode {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  struct Entry;

  Kind kind = Kind::kNull;
  std::string text;              // scalar text as written (kScalar only).
  bool quoted = false;           // scalar was quoted, so it is a string and never a number.
  std::vector<TreeNode> items;   // kSequence.
  std::vector<Entry> entries;    // kMap, in file order (merging keeps first-seen order).
  SourceLocation source;         // file as displayed in messages, 1-based line.
  std::filesystem::path folder;  // absolute folder of that file: base of relative paths.
  std::string key_path;          // dotted key within its file, e.g. "objects[3].xyz".

  bool IsMap() const { return kind == Kind::kMap; }
  bool IsSequence() const { return kind == Kind::kSequence; }
  bool IsScalar() const { return kind == Kind::kScalar; }
  // The entry's value for `key`, or nullptr (kMap only; nullptr for other kinds).
  const TreeNode* Find(const std::string& key) const;
  // The value as written, in YAML flow style ("[.nan, 2, 0.5]"), shortened when long.
  std::string FlowText() const;
};

struct TreeNode::Entry {
  std::string key;
  SourceLocation key_source;
  TreeNode value;
};

// Reads the scene file at `path` (shown in messages as written) and every file it includes,
// and merges them into one map per the `include` rules of scenes/README.md: maps merge key by
// key with the including file winning, top-level `structure`, `objects`, `distractors` and
// `clutter` append (included files first), `trajectory` is replaced as a whole. Checks `format` in
// every file. Problems (unreadable files, YAML syntax, include cycles, ...) are appended to
// `problems`; returns nullopt when no tree could be built at all.
std::optional<TreeNode> LoadSceneTree(const std::filesystem::path& path,
                                      std::vector<Problem>& problems);

// Reads one YAML file (no includes) whose top level is a map declaring `format: <format>`, the
// `format` entry taken out. Problems (unreadable file, YAML syntax, not a map, missing or wrong
// format) are appended to `problems`; nullopt when no tree could be built. For the other
// semloc YAML files (suites), so they report errors as scenes do.
std::optional<TreeNode> LoadYamlFile(const std::filesystem::path& path, const std::string& format,
                                     std::vector<Problem>& problems);

// Merges each "dotted.key=VALUE" of `overrides` over `tree` with the include rules (the
// override wins). VALUE is parsed as YAML. Problems (no '=', empty key, YAML syntax) are named
// "--set" and appended to `problems`.
void ApplyOverrides(TreeNode& tree, const std::vector<std::string>& overrides,
                    std::vector<Problem>& problems);

// Limits on one YAML file, checked before its contents are copied or parsed: its size, the nodes
// it expands to (each use of an alias counts the aliased nodes again, so a file of a few lines
// cannot expand to billions) and its nesting depth. Beyond them the loaders report a problem
// naming the file, the line and the limit. The shipped scenes are under 20 KB and a few thousand
// nodes; generated clutter scenes stay far below too.
inline constexpr long kMaxYamlFileBytes = 64L << 20;
inline constexpr long kMaxYamlNodes = 200'000;
inline constexpr int kMaxYamlDepth = 64;

// The `format` value every scene file must declare.
inline constexpr const char* kSceneFormat = "semloc-scene/1";

}  // namespace semloc::scenes
