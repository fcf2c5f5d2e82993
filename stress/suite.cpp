#include "stress/suite.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "scenes/field_reader.h"
#include "scenes/yaml_tree.h"
#include "stress/transform_registry.h"

namespace semloc::stress {
namespace {

namespace fs = std::filesystem;
using scenes::Bound;
using scenes::FieldReader;
using scenes::TreeNode;

const std::vector<std::string> kSuiteKeys = {"name", "cases"};
const std::vector<std::string> kCaseKeys = {"name",  "scene",  "transforms", "run",
                                            "seeds", "oracle", "expect"};
const std::vector<std::string> kRunKeys = {
    "detectors",     "localizer",         "particles", "steps",     "first_frames", "injection",
    "initial_reset", "initial_particles", "gain",      "tempering", "initial_modes"};
const std::vector<std::string> kSeedRangeKeys = {"first", "count"};
const std::vector<std::string> kSweepKeys = {"from", "to", "step"};
const std::vector<std::string> kOracleKeys = {"cell_m"};
const std::vector<std::string> kExpectKeys = {
    "min_success_rate",        "max_median_converged_step",
    "min_mode_coverage",       "max_overconfidence",
    "max_lost_rate",           "max_wrong_choice_rate",
    "max_world_ambiguous_rate"};
constexpr int kMaxSweep = 10000;

// The runs of one case (ExpandSuite), in floating point so a sweep bomb cannot overflow.
double CaseRuns(const SuiteCase& c) {
  double runs =
      static_cast<double>(c.seeds.size()) * static_cast<double>(c.run.first_frames.size());
  for (const TransformSpec& t : c.transforms) {
    for (const SweptParam& p : t.params) runs *= static_cast<double>(p.values.size());
  }
  return runs;
}

bool IsName(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!(std::islower(static_cast<unsigned char>(c)) ||
          std::isdigit(static_cast<unsigned char>(c)) || c == '_')) {
      return false;
    }
  }
  return true;
}

class SuiteParser {
 public:
  explicit SuiteParser(std::vector<Problem>& problems) : problems_(problems), read_(problems) {}

  void Parse(const TreeNode& root, Suite& suite) {
    if (!read_.CheckMap(root, "a map {format, name, cases}", "a suite", kSuiteKeys)) return;
    if (const TreeNode* name = read_.Get(root, "name", true, "the suite's name ([a-z0-9_]+)")) {
      if (auto text = read_.Text(*name, "the suite's name ([a-z0-9_]+)")) {
        if (IsName(*text)) {
          suite.name = *text;
        } else {
          read_.Report(*name, "a name of lower-case letters, digits and _");
        }
      }
    }
    const TreeNode* cases = read_.Get(root, "cases", true, "a list of cases");
    if (cases == nullptr) return;
    if (!cases->IsSequence() || cases->items.empty()) {
      read_.Report(*cases, "a non-empty list of cases");
      return;
    }
    std::set<std::string> names;
    for (const TreeNode& item : cases->items) {
      SuiteCase c;
      if (ParseCase(item, c)) {
        // An invalid name was reported already and is left empty.
        if (!c.name.empty() && !names.insert(c.name).second) {
          read_.Report(*item.Find("name"), "a case name not used before in the suite");
        }
        suite.cases.push_back(std::move(c));
      }
    }
    // Every swept list multiplies the runs: six lists of 59 values through YAML aliases would
    // be 4e10 runs, which ExpandSuite would try to hold.
    double total = 0.0;
    for (const SuiteCase& c : suite.cases) total += CaseRuns(c);
    if (total > static_cast<double>(kMaxSuiteRuns)) {
      std::ostringstream what;
      what << "expected at most " << kMaxSuiteRuns
           << " runs in a suite (the product of a case's swept "
           << "values, seeds and first frames, summed over the cases); these cases make "
           << std::setprecision(3) << total;
      problems_.push_back(Problem{.file = cases->source.file,
                                  .line = cases->source.line,
                                  .key = cases->key_path,
                                  .expected = what.str()});
    }
  }

 private:
  bool ParseCase(const TreeNode& node, SuiteCase& c) {
    if (!read_.CheckMap(node, "a case map {name, scene, transforms, run, seeds, expect}", "a case",
                        kCaseKeys)) {
      return false;
    }
    c.line = node.source.line;
    if (const TreeNode* name = read_.Get(node, "name", true, "the case's name ([a-z0-9_]+)")) {
      if (name->IsScalar() && IsName(name->text)) {
        c.name = name->text;
      } else {
        read_.Report(*name, "a name of lower-case letters, digits and _");
      }
    }
    if (const TreeNode* scene = read_.Get(node, "scene", true, "a scene file")) {
      if (auto path = read_.Path(*scene, "a scene file")) {
        std::error_code error;
        if (!fs::is_regular_file(*path, error)) {
          read_.Report(*scene, "an existing scene file (" + path->string() + " not found)");
        }
        c.scene = *path;
      }
    }
    if (const TreeNode* transforms = node.Find("transforms")) ParseTransforms(*transforms, c);
    if (const TreeNode* run = node.Find("run")) ParseRun(*run, c.run);
    if (const TreeNode* seeds = node.Find("seeds")) ParseSeeds(*seeds, c.seeds);
    if (const TreeNode* oracle = node.Find("oracle")) {
      if (read_.CheckMap(*oracle, "a map {cell_m}", "oracle", kOracleKeys)) {
        if (const TreeNode* cell = oracle->Find("cell_m")) {
          if (auto v = read_.Number(*cell, Bound::kPositive, "metres")) c.oracle_cell_m = *v;
        }
      }
    }
    if (const TreeNode* expect = node.Find("expect")) ParseExpect(*expect, c.expect);
    return true;
  }

  void ParseTransforms(const TreeNode& node, SuiteCase& c) {
    if (!node.IsSequence()) {
      read_.Report(node, "a list of transforms, each {name: {parameters}}");
      return;
    }
    bool world_only_seen = false;
    for (const TreeNode& item : node.items) {
      if (!item.IsMap() || item.entries.size() != 1) {
        read_.Report(item, "one transform {name: {parameters}}");
        continue;
      }
      const TreeNode::Entry& entry = item.entries[0];
      const TransformSchema* schema = FindTransform(entry.key);
      if (schema == nullptr) {
        std::string names;
        for (const TransformSchema& s : TransformSchemas()) {
          if (!names.empty()) names += ", ";
          names += s.name;
        }
        read_.ReportKey(entry, "a transform: " + names);
        continue;
      }
      if (schema->moves_landmarks && world_only_seen) {
        read_.ReportKey(entry,
                        "transforms that move the map's landmarks (symmetrize, lattice) "
                        "before the world-only ones");
      }
      world_only_seen = world_only_seen || schema->world_only;
      TransformSpec spec{.name = schema->name, .line = entry.key_source.line};
      ParseParams(entry.value, *schema, spec);
      c.transforms.push_back(std::move(spec));
    }
  }

  void ParseParams(const TreeNode& node, const TransformSchema& schema, TransformSpec& spec) {
    std::vector<std::string> known;
    for (const ParamSchema& p : schema.params) known.push_back(p.name);
    const bool empty = node.kind == TreeNode::Kind::kNull;
    if (!empty && !read_.CheckMap(node, "a map of parameters", schema.name, known)) return;
    for (const ParamSchema& p : schema.params) {
      const TreeNode* value = empty ? nullptr : node.Find(p.name);
      SweptParam swept{.name = p.name};
      if (value == nullptr) {
        if (!p.fallback) {
          if (empty) {
            problems_.push_back(Problem{.file = node.source.file,
                                        .line = node.source.line,
                                        .key = schema.name + "." + p.name,
                                        .expected = "missing; expected " + Describe(p)});
          } else {
            read_.ReportMissing(node, p.name, Describe(p));
          }
          continue;
        }
        swept.values.push_back(*p.fallback);
      } else {
        swept.values = Values(*value, p);
        if (swept.values.empty()) continue;
      }
      spec.params.push_back(std::move(swept));
    }
  }

  static std::string Describe(const ParamSchema& p) {
    std::string range;
    if (std::isfinite(p.min) || std::isfinite(p.max)) {
      const auto bound = [&](double v) {
        if (!std::isfinite(v)) return std::string(v < 0 ? "-inf" : "inf");
        return p.type == ParamType::kInteger ? std::to_string(static_cast<long long>(v))
                                             : scenes::FormatNumber(v);
      };
      range = " in [" + bound(p.min) + ", " + bound(p.max) + "]";
    }
    const std::string unit = p.unit.empty() ? "" : " (" + p.unit + ")";
    switch (p.type) {
      case ParamType::kNumber:
        return "a number" + range + unit + ", a list of them or {from, to, step}";
      case ParamType::kInteger:
        return "a whole number" + range + ", a list of them or {from, to, step}";
      case ParamType::kPoint:
        return "a point [x, y]" + unit + " or a list of points";
      case ParamType::kText: {
        if (p.choices.empty()) return "a name";
        std::string names;
        for (const std::string& c : p.choices) {
          if (!names.empty()) names += " or ";
          names += c;
        }
        return names;
      }
    }
    return "";
  }

  // One value of parameter `p` from a scalar (or a point's [x, y]); reported if it does not fit.
  std::optional<ParamValue> One(const TreeNode& node, const ParamSchema& p) {
    if (p.type == ParamType::kText) {
      const bool allowed = p.choices.empty() || std::find(p.choices.begin(), p.choices.end(),
                                                          node.text) != p.choices.end();
      if (node.IsScalar() && !node.text.empty() && allowed) return ParamValue{.text = node.text};
      read_.Report(node, Describe(p));
      return std::nullopt;
    }
    if (p.type == ParamType::kPoint) {
      if (auto v = read_.Numbers(node, 2, Bound::kAny, "metres")) {
        return ParamValue{.numbers = {(*v)[0], (*v)[1]}};
      }
      return std::nullopt;
    }
    const std::optional<double> v =
        node.IsScalar() && !node.quoted ? scenes::ParseYamlNumber(node.text) : std::nullopt;
    const bool integral = v && std::floor(*v) == *v;
    if (!v || !std::isfinite(*v) || *v < p.min || *v > p.max ||
        (p.type == ParamType::kInteger && !integral)) {
      read_.Report(node, Describe(p));
      return std::nullopt;
    }
    return ParamValue{.numbers = {*v}};
  }

  std::vector<ParamValue> Values(const TreeNode& node, const ParamSchema& p) {
    std::vector<ParamValue> values;
    const bool point_list = p.type == ParamType::kPoint && node.IsSequence() &&
                            !node.items.empty() && node.items[0].IsSequence();
    if (node.IsSequence() && (p.type != ParamType::kPoint || point_list)) {
      if (node.items.empty()) read_.Report(node, Describe(p));
      for (const TreeNode& item : node.items) {
        if (auto v = One(item, p)) values.push_back(*v);
      }
      return values;
    }
    if (node.IsMap() && (p.type == ParamType::kNumber || p.type == ParamType::kInteger)) {
      return Sweep(node, p);
    }
    if (auto v = One(node, p)) values.push_back(*v);
    return values;
  }

  std::vector<ParamValue> Sweep(const TreeNode& node, const ParamSchema& p) {
    if (!read_.CheckMap(node, Describe(p), p.name, kSweepKeys)) return {};
    std::optional<ParamValue> from, to, step;
    for (const auto& [key, slot] : {std::pair{"from", &from}, {"to", &to}, {"step", &step}}) {
      if (const TreeNode* v = read_.Get(node, key, true, "a number")) *slot = One(*v, p);
    }
    if (!from || !to || !step) return {};
    const double a = from->numbers[0], b = to->numbers[0], s = step->numbers[0];
    if (!(s > 0.0) || b < a || (b - a) / s > kMaxSweep) {
      read_.Report(node, "{from, to, step} with step > 0, from <= to and at most " +
                             std::to_string(kMaxSweep) + " values");
      return {};
    }
    std::vector<ParamValue> values;
    const int n = static_cast<int>(std::floor((b - a) / s + 1e-9));
    for (int i = 0; i <= n; ++i) values.push_back(ParamValue{.numbers = {a + i * s}});
    return values;
  }

  void ParseRun(const TreeNode& node, RunSettings& run) {
    if (!read_.CheckMap(node, "a map of run settings", "run", kRunKeys)) return;
    if (const TreeNode* d = node.Find("detectors")) {
      run.detectors.clear();
      const std::vector<TreeNode> items = d->IsSequence() ? d->items : std::vector<TreeNode>{*d};
      for (const TreeNode& item : items) {
        auto kind = read_.Choice<harness::DetectorKind>(
            item, {{"soft", harness::DetectorKind::kSoft},
                   {"hard", harness::DetectorKind::kHard},
                   {"oracle", harness::DetectorKind::kOracle},
                   {"features", harness::DetectorKind::kFeatures}});
        if (kind) run.detectors.push_back(*kind);
      }
      if (run.detectors.empty()) {
        if (items.empty()) read_.Report(*d, "soft, hard, oracle or features, or a list of them");
        run.detectors = {harness::DetectorKind::kOracle};
      }
    }
    if (const TreeNode* l = node.Find("localizer")) {
      if (auto kind = read_.Choice<harness::LocalizerKind>(
              *l, {{"pf", harness::LocalizerKind::kParticleFilter},
                   {"grid", harness::LocalizerKind::kGrid}})) {
        run.localizer = *kind;
      }
    }
    if (const TreeNode* p = node.Find("particles")) {
      if (auto v = read_.Integer(*p, 1)) run.particles = static_cast<int>(*v);
    }
    if (const TreeNode* s = node.Find("steps")) {
      if (auto v = read_.Integer(*s, 1)) run.steps = static_cast<int>(*v);
    }
    if (const TreeNode* f = node.Find("first_frames")) {
      run.first_frames.clear();
      const std::vector<TreeNode> items = f->IsSequence() ? f->items : std::vector<TreeNode>{*f};
      for (const TreeNode& item : items) {
        if (auto v = read_.Integer(item, 0)) run.first_frames.push_back(static_cast<int>(*v));
      }
      if (run.first_frames.empty()) {
        read_.Report(*f, "a frame index >= 0 or a non-empty list of them");
        run.first_frames = {0};
      }
    }
    if (const TreeNode* i = node.Find("injection")) {
      if (auto v = read_.Number(*i, Bound::kUnit, "")) run.injection = *v;
    }
    if (const TreeNode* i = node.Find("initial_reset")) {
      auto v = read_.Number(*i, Bound::kUnit, "");
      if (v && *v >= 1.0) {
        read_.Report(*i, "a share in [0, 1)");
      } else if (v) {
        run.initial_reset = *v;
      }
    }
    if (const TreeNode* i = node.Find("initial_particles")) {
      auto v = read_.Integer(*i, 1);
      if (v && *v < run.particles) {
        read_.Report(*i, "a particle count >= particles (" + std::to_string(run.particles) + ")");
      } else if (v) {
        run.initial_particles = static_cast<int>(*v);
      }
    }
    if (const TreeNode* m = node.Find("initial_modes")) {
      if (m->IsScalar() && (m->text == "grid" || m->text == "likelihood")) {
        run.initial_modes = localization::ParseResetModes(m->text, "initial_modes");
      } else {
        read_.Report(*m, "grid or likelihood");
      }
    }
    if (const TreeNode* g = node.Find("gain")) {
      auto v = read_.Number(*g, Bound::kPositive, "");
      if (v) run.gain = *v;
    }
    if (const TreeNode* t = node.Find("tempering")) {
      auto v = read_.Number(*t, Bound::kNonNegative, "");
      if (v) run.tempering = *v;
    }
  }

  void ParseSeeds(const TreeNode& node, std::vector<std::uint64_t>& seeds) {
    seeds.clear();
    if (node.IsMap()) {
      if (!read_.CheckMap(node, "{first, count}", "seeds", kSeedRangeKeys)) return;
      std::uint64_t first = 1;
      std::int64_t count = 0;
      if (const TreeNode* f = node.Find("first")) {
        if (auto v = read_.Unsigned(*f)) first = *v;
      }
      if (const TreeNode* c = read_.Get(node, "count", true, "a whole number >= 1")) {
        if (auto v = read_.Integer(*c, 1)) count = *v;
      }
      for (std::int64_t i = 0; i < count && i < kMaxSweep; ++i) seeds.push_back(first + i);
    } else {
      const std::vector<TreeNode> items =
          node.IsSequence() ? node.items : std::vector<TreeNode>{node};
      for (const TreeNode& item : items) {
        if (auto v = read_.Unsigned(item)) seeds.push_back(*v);
      }
    }
    if (seeds.empty()) {
      read_.Report(node, "a seed, a list of seeds or {first, count}");
      seeds = {1};
    }
  }

  void ParseExpect(const TreeNode& node, Expectations& e) {
    if (!read_.CheckMap(node, "a map of expectations", "expect", kExpectKeys)) return;
    const auto unit = [&](const char* key, std::optional<double>& into) {
      if (const TreeNode* v = node.Find(key)) {
        if (auto x = read_.Number(*v, Bound::kUnit, "")) into = *x;
      }
    };
    unit("min_success_rate", e.min_success_rate);
    unit("min_mode_coverage", e.min_mode_coverage);
    unit("max_overconfidence", e.max_overconfidence);
    unit("max_lost_rate", e.max_lost_rate);
    unit("max_wrong_choice_rate", e.max_wrong_choice_rate);
    unit("max_world_ambiguous_rate", e.max_world_ambiguous_rate);
    if (const TreeNode* v = node.Find("max_median_converged_step")) {
      if (auto x = read_.Number(*v, Bound::kPositive, "steps")) e.max_median_converged_step = *x;
    }
  }

  std::vector<Problem>& problems_;
  FieldReader read_;
};

}  // namespace

std::string ParamValue::Label() const {
  if (numbers.empty()) return text;
  std::string out;
  for (size_t i = 0; i < numbers.size(); ++i) {
    if (i > 0) out += ":";
    out += scenes::FormatNumber(numbers[i]);
  }
  return out;
}

bool Expectations::any() const {
  return min_success_rate || max_median_converged_step || min_mode_coverage || max_overconfidence ||
         max_lost_rate || max_wrong_choice_rate;
}

Suite LoadSuite(const fs::path& path) {
  std::vector<Problem> problems;
  std::optional<TreeNode> tree = scenes::LoadYamlFile(path, kSuiteFormat, problems);
  Suite suite;
  suite.file = path;
  if (tree) SuiteParser(problems).Parse(*tree, suite);
  if (!problems.empty()) throw InputError(std::move(problems));
  std::ifstream in(path, std::ios::binary);
  suite.text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return suite;
}

std::vector<TransformCall> CallsAt(const std::vector<TransformSpec>& specs,
                                   const std::vector<int>& value_index, std::string* label) {
  std::vector<TransformCall> calls;
  size_t k = 0;
  if (label) label->clear();
  for (const TransformSpec& spec : specs) {
    TransformCall call{.name = spec.name};
    for (const SweptParam& p : spec.params) {
      const int i = value_index.at(k++);
      call.params.emplace_back(p.name, p.values.at(i));
      if (label && p.values.size() > 1) {
        if (!label->empty()) *label += " ";
        *label += spec.name + "." + p.name + "=" + p.values[i].Label();
      }
    }
    calls.push_back(std::move(call));
  }
  return calls;
}

std::vector<RunSpec> ExpandSuite(const Suite& suite) {
  std::vector<RunSpec> runs;
  for (size_t c = 0; c < suite.cases.size(); ++c) {
    const SuiteCase& sc = suite.cases[c];
    std::vector<int> sizes;
    for (const TransformSpec& t : sc.transforms) {
      for (const SweptParam& p : t.params) sizes.push_back(static_cast<int>(p.values.size()));
    }
    std::vector<int> index(sizes.size(), 0);
    for (int group = 0;; ++group) {
      std::string label;
      const std::vector<TransformCall> calls = CallsAt(sc.transforms, index, &label);
      for (std::uint64_t seed : sc.seeds) {
        for (int frame : sc.run.first_frames) {
          runs.push_back(RunSpec{.index = static_cast<int>(runs.size()),
                                 .case_index = static_cast<int>(c),
                                 .group = group,
                                 .label = label,
                                 .calls = calls,
                                 .seed = seed,
                                 .first_frame = frame});
        }
      }
      // Odometer order: the last swept parameter fastest.
      int k = static_cast<int>(index.size()) - 1;
      while (k >= 0 && ++index[k] == sizes[k]) index[k--] = 0;
      if (k < 0) break;
    }
  }
  return runs;
}

}  // namespace semloc::stress
