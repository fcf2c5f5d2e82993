#include "scenes/yaml_tree.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

namespace semloc::scenes {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxFlowTextChars = 80;

// Top-level lists that `include` appends to rather than replaces.
bool IsAppendedList(const std::string& key) {
  return key == "structure" || key == "objects" || key == "distractors" || key == "clutter";
}

void AppendFlowText(const TreeNode& node, std::string& out) {
  switch (node.kind) {
    case TreeNode::Kind::kNull:
      out += "null";
      break;
    case TreeNode::Kind::kScalar:
      out += node.quoted ? "\"" + node.text + "\"" : node.text;
      break;
    case TreeNode::Kind::kSequence:
      out += '[';
      for (std::size_t i = 0; i < node.items.size() && out.size() <= kMaxFlowTextChars; ++i) {
        if (i > 0) out += ", ";
        AppendFlowText(node.items[i], out);
      }
      out += ']';
      break;
    case TreeNode::Kind::kMap:
      out += '{';
      for (std::size_t i = 0; i < node.entries.size() && out.size() <= kMaxFlowTextChars; ++i) {
        if (i > 0) out += ", ";
        out += node.entries[i].key + ": ";
        AppendFlowText(node.entries[i].value, out);
      }
      out += '}';
      break;
  }
}

// Per-file context while copying a yaml-cpp document.
struct FileContext {
  std::string display;  // file as shown in messages.
  fs::path folder;      // absolute.
};

int LineOf(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

// What one file may expand to. yaml-cpp shares an aliased node; copying it into the tree copies
// it at every use, so nine levels of nine aliases each would be 9^9 nodes. The nodes are counted
// first, without copying, and a file past the limits gets one problem and no tree.
class NodeBudget {
 public:
  // True when `document` expands to at most kMaxYamlNodes nodes, kMaxYamlDepth deep; otherwise
  // false with a problem naming where the limit was passed.
  bool Check(const YAML::Node& document, const FileContext& file, std::vector<Problem>& problems) {
    if (Count(document, 0)) return true;
    std::string key_path;
    for (const Step& step : path_) {
      if (step.key != nullptr) {
        if (!key_path.empty()) key_path += '.';
        key_path += *step.key;
      } else {
        key_path += '[';
        key_path += std::to_string(step.index);
        key_path += ']';
      }
    }
    const bool too_deep = static_cast<int>(path_.size()) > kMaxYamlDepth;
    problems.push_back(Problem{
        .file = file.display,
        .line = LineOf(failed_at_),
        .key = key_path,
        .value = too_deep ? "nested " + std::to_string(path_.size()) + " deep"
                          : "more than " + std::to_string(kMaxYamlNodes) + " nodes",
        .expected = too_deep ? "at most " + std::to_string(kMaxYamlDepth) + " levels of nesting"
                             : "at most " + std::to_string(kMaxYamlNodes) +
                                   " nodes in one file (each use of an alias counts its nodes "
                                   "again)"});
    return false;
  }

 private:
  struct Step {
    const std::string* key = nullptr;  // map entry, or
    int index = 0;                     // sequence item.
  };

  // Depth-first; on failure path_ holds the way to the node where the count ran out.
  bool Count(const YAML::Node& node, int depth) {
    if (--nodes_left_ < 0 || depth > kMaxYamlDepth) {
      failed_at_ = node;
      return false;
    }
    if (node.IsSequence()) {
      int index = 0;
      for (const YAML::Node& item : node) {
        path_.push_back({nullptr, index++});
        if (!Count(item, depth + 1)) return false;
        path_.pop_back();
      }
    } else if (node.IsMap()) {
      for (const auto& key_value : node) {
        path_.push_back({key_value.first.IsScalar() ? &key_value.first.Scalar() : nullptr, 0});
        if (!Count(key_value.second, depth + 1)) return false;
        path_.pop_back();
      }
    }
    return true;
  }

  long nodes_left_ = kMaxYamlNodes;
  std::vector<Step> path_;
  YAML::Node failed_at_;
};

TreeNode Convert(const YAML::Node& node, const FileContext& file, const std::string& key_path,
                 std::vector<Problem>& problems) {
  TreeNode out;
  out.source = SourceLocation{file.display, LineOf(node)};
  out.folder = file.folder;
  out.key_path = key_path;
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      out.kind = TreeNode::Kind::kScalar;
      out.text = node.Scalar();
      // yaml-cpp gives quoted scalars the non-specific tag "!", plain ones "?".
      out.quoted = node.Tag() == "!";
      break;
    case YAML::NodeType::Sequence: {
      out.kind = TreeNode::Kind::kSequence;
      std::size_t index = 0;
      for (const YAML::Node& item : node) {
        out.items.push_back(
            Convert(item, file, key_path + "[" + std::to_string(index) + "]", problems));
        ++index;
      }
      break;
    }
    case YAML::NodeType::Map:
      out.kind = TreeNode::Kind::kMap;
      for (const auto& key_value : node) {
        const YAML::Node key = key_value.first;
        const YAML::Node value = key_value.second;
        const SourceLocation key_source{file.display, LineOf(key)};
        if (!key.IsScalar()) {
          problems.push_back(Problem{.file = file.display,
                                     .line = key_source.line,
                                     .key = key_path,
                                     .expected = "expected plain text keys in a map"});
          continue;
        }
        const std::string name = key.Scalar();
        const std::string child_path = key_path.empty() ? name : key_path + "." + name;
        if (out.Find(name) != nullptr) {
          problems.push_back(Problem{.file = file.display,
                                     .line = key_source.line,
                                     .key = child_path,
                                     .expected = "duplicate key"});
          continue;
        }
        out.entries.push_back(
            TreeNode::Entry{name, key_source, Convert(value, file, child_path, problems)});
      }
      break;
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      out.kind = TreeNode::Kind::kNull;
      break;
  }
  return out;
}

// Merges `over` (the including file) into `base` (what it includes): maps key by key, the
// including file winning; at the top level (`top`) appends the listed sequences and replaces
// `trajectory` whole.
void MergeInto(TreeNode& base, TreeNode over, bool top) {
  if (!(base.IsMap() && over.IsMap())) {
    base = std::move(over);
    return;
  }
  base.source = over.source;
  base.folder = over.folder;
  base.key_path = over.key_path;
  for (TreeNode::Entry& entry : over.entries) {
    auto it = std::find_if(base.entries.begin(), base.entries.end(),
                           [&](const TreeNode::Entry& e) { return e.key == entry.key; });
    if (it == base.entries.end()) {
      base.entries.push_back(std::move(entry));
      continue;
    }
    it->key_source = entry.key_source;
    if (top && IsAppendedList(entry.key) && it->value.IsSequence() && entry.value.IsSequence()) {
      for (TreeNode& item : entry.value.items) it->value.items.push_back(std::move(item));
      it->value.source = entry.value.source;
    } else if (top && entry.key == "trajectory") {
      it->value = std::move(entry.value);
    } else {
      MergeInto(it->value, std::move(entry.value), /*top=*/false);
    }
  }
}

// Removes and returns the entry `key` of a map node, if present.
std::optional<TreeNode::Entry> TakeEntry(TreeNode& map, const std::string& key) {
  auto it = std::find_if(map.entries.begin(), map.entries.end(),
                         [&](const TreeNode::Entry& e) { return e.key == key; });
  if (it == map.entries.end()) return std::nullopt;
  TreeNode::Entry entry = std::move(*it);
  map.entries.erase(it);
  return entry;
}

fs::path Identity(const fs::path& path) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(path, error);
  return error ? path.lexically_normal() : canonical;
}

// The YAML map in `path` (shown as `display`), or nullopt with a problem: `unreadable` when the
// file cannot be read, the parser's message for bad YAML, `not_a_map` for another top level.
std::optional<YAML::Node> ReadYamlMap(const fs::path& path, const std::string& display,
                                      const std::string& unreadable, const std::string& not_a_map,
                                      std::vector<Problem>& problems) {
  std::ifstream in(path, std::ios::binary);
  std::error_code error;
  if (!in || !fs::is_regular_file(path, error)) {
    problems.push_back(Problem{.file = display, .expected = unreadable});
    return std::nullopt;
  }
  const auto bytes = fs::file_size(path, error);
  if (!error && bytes > static_cast<std::uintmax_t>(kMaxYamlFileBytes)) {
    problems.push_back(Problem{
        .file = display,
        .value = std::to_string(bytes) + " bytes",
        .expected = "at most " + std::to_string(kMaxYamlFileBytes) + " bytes for a YAML file"});
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node document;
  try {
    document = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    problems.push_back(Problem{.file = display,
                               .line = e.mark.is_null() ? 0 : e.mark.line + 1,
                               .expected = "invalid YAML: " + e.msg});
    return std::nullopt;
  }
  if (!document.IsMap()) {
    problems.push_back(
        Problem{.file = display,
                .line = document.IsDefined() && !document.IsNull() ? LineOf(document) : 0,
                .expected = not_a_map});
    return std::nullopt;
  }
  return document;
}

// Takes the `format` entry out of `tree`, reporting it missing or other than `format`.
void CheckFormat(TreeNode& tree, const std::string& display, const std::string& format,
                 std::vector<Problem>& problems) {
  std::optional<TreeNode::Entry> declared = TakeEntry(tree, "format");
  if (!declared) {
    problems.push_back(Problem{.file = display,
                               .line = tree.source.line,
                               .key = "format",
                               .expected = "missing; expected " + format});
  } else if (!declared->value.IsScalar() || declared->value.text != format) {
    problems.push_back(Problem{.file = display,
                               .line = declared->value.source.line,
                               .key = "format",
                               .value = declared->value.FlowText(),
                               .expected = "expected " + format});
  }
}

class SceneTreeLoader {
 public:
  explicit SceneTreeLoader(std::vector<Problem>& problems) : problems_(problems) {}

  // Loads `absolute` (shown as `display`) with its includes; nullopt if nothing usable.
  std::optional<TreeNode> Load(const fs::path& absolute, const std::string& display) {
    const std::optional<YAML::Node> document = ReadYamlMap(
        absolute, display, "cannot read scene file",
        std::string("expected a map of scene keys starting with format: ") + kSceneFormat,
        problems_);
    if (!document) return std::nullopt;

    const FileContext file{display, absolute.parent_path()};
    if (!NodeBudget().Check(*document, file, problems_)) return std::nullopt;
    TreeNode own = Convert(*document, file, "", problems_);
    CheckFormat(own, display, kSceneFormat, problems_);

    chain_.push_back({Identity(absolute), display});
    std::optional<TreeNode> merged;
    if (std::optional<TreeNode::Entry> include = TakeEntry(own, "include")) {
      for (const TreeNode* item : IncludeItems(include->value)) {
        if (std::optional<TreeNode> included = LoadInclude(*item, file)) {
          if (merged) {
            MergeInto(*merged, std::move(*included), /*top=*/true);
          } else {
            merged = std::move(included);
          }
        }
      }
    }
    chain_.pop_back();

    if (!merged) return own;
    MergeInto(*merged, std::move(own), /*top=*/true);
    return merged;
  }

 private:
  struct ChainLink {
    fs::path identity;
    std::string display;
  };

  // The file names of an `include` value (one name or a list of names); reports other shapes.
  std::vector<const TreeNode*> IncludeItems(const TreeNode& value) {
    std::vector<const TreeNode*> items;
    if (value.IsScalar()) {
      items.push_back(&value);
    } else if (value.IsSequence()) {
      for (const TreeNode& item : value.items) items.push_back(&item);
    }
    const bool all_names = !items.empty() && std::all_of(items.begin(), items.end(), [](auto* i) {
      return i->IsScalar() && !i->text.empty();
    });
    if (!all_names && !(value.IsSequence() && value.items.empty())) {
      problems_.push_back(Problem{.file = value.source.file,
                                  .line = value.source.line,
                                  .key = "include",
                                  .value = value.FlowText(),
                                  .expected = "expected a file name or a list of file names"});
      return {};
    }
    return items;
  }

  std::optional<TreeNode> LoadInclude(const TreeNode& item, const FileContext& including) {
    const fs::path named(item.text);
    const fs::path absolute = (named.is_absolute() ? named : including.folder / named);
    const std::string display =
        named.is_absolute()
            ? named.string()
            : (fs::path(including.display).parent_path() / named).lexically_normal().string();
    const auto problem = [&](std::string expected) {
      problems_.push_back(Problem{.file = including.display,
                                  .line = item.source.line,
                                  .key = "include",
                                  .value = item.text,
                                  .expected = std::move(expected)});
    };

    const fs::path identity = Identity(absolute);
    const auto in_chain = std::find_if(chain_.begin(), chain_.end(), [&](const ChainLink& link) {
      return link.identity == identity;
    });
    if (in_chain != chain_.end()) {
      std::string cycle;
      for (auto it = in_chain; it != chain_.end(); ++it) cycle += it->display + " includes ";
      problem(cycle + display + ": include cycle");
      return std::nullopt;
    }
    std::error_code error;
    if (!fs::exists(absolute, error)) {
      problem("included file not found: " + absolute.lexically_normal().string());
      return std::nullopt;
    }
    if (!fs::is_regular_file(absolute, error)) {
      problem("included path is not a regular file: " + absolute.lexically_normal().string());
      return std::nullopt;
    }
    return Load(absolute.lexically_normal(), display);
  }

  std::vector<Problem>& problems_;
  std::vector<ChainLink> chain_;  // files being loaded, outermost first.
};

}  // namespace

const TreeNode* TreeNode::Find(const std::string& key) const {
  for (const Entry& entry : entries) {
    if (entry.key == key) return &entry.value;
  }
  return nullptr;
}

std::string TreeNode::FlowText() const {
  std::string out;
  AppendFlowText(*this, out);
  if (out.size() > kMaxFlowTextChars) out = out.substr(0, kMaxFlowTextChars) + "...";
  return out;
}

std::optional<TreeNode> LoadSceneTree(const fs::path& path, std::vector<Problem>& problems) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error).lexically_normal();
  return SceneTreeLoader(problems).Load(error ? path : absolute, path.string());
}

std::optional<TreeNode> LoadYamlFile(const fs::path& path, const std::string& format,
                                     std::vector<Problem>& problems) {
  const std::string display = path.string();
  const std::optional<YAML::Node> document =
      ReadYamlMap(path, display, "cannot read file",
                  "expected a map starting with format: " + format, problems);
  if (!document) return std::nullopt;
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error).lexically_normal();
  const FileContext file{display, absolute.parent_path()};
  if (!NodeBudget().Check(*document, file, problems)) return std::nullopt;
  TreeNode tree = Convert(*document, file, "", problems);
  CheckFormat(tree, display, format, problems);
  return tree;
}

void ApplyOverrides(TreeNode& tree, const std::vector<std::string>& overrides,
                    std::vector<Problem>& problems) {
  std::error_code error;
  const FileContext context{"--set", fs::current_path(error)};
  for (const std::string& override_text : overrides) {
    const auto equals = override_text.find('=');
    const std::string key = override_text.substr(0, equals);
    std::vector<std::string> parts;
    std::stringstream words(key);
    for (std::string part; std::getline(words, part, '.');) parts.push_back(part);
    const bool empty_part =
        std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); });
    if (equals == std::string::npos || parts.empty() || empty_part) {
      problems.push_back(Problem{.key = "--set",
                                 .value = override_text,
                                 .expected = "expected KEY=VALUE with a dotted scene key, e.g. "
                                             "sensors.laser_2d.noise.range_sigma=0.02"});
      continue;
    }
    YAML::Node value;
    try {
      value = YAML::Load(override_text.substr(equals + 1));
    } catch (const YAML::Exception& e) {
      problems.push_back(Problem{.key = "--set " + key,
                                 .value = override_text.substr(equals + 1),
                                 .expected = std::string("expected a YAML value: ") + e.msg});
      continue;
    }
    // Build {a: {b: {c: VALUE}}} from the inside out.
    YAML::Node nested = value;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
      YAML::Node map(YAML::NodeType::Map);
      map[*it] = nested;
      nested = map;
    }
    if (!NodeBudget().Check(nested, context, problems)) continue;
    MergeInto(tree, Convert(nested, context, "", problems), /*top=*/true);
  }
}

}  // namespace semloc::scenes
