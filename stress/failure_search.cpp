#include "stress/failure_search.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "scenes/field_reader.h"
#include "stress/stress_runner.h"
#include "stress/transform_registry.h"

namespace semloc::stress {
namespace {

namespace fs = std::filesystem;

double Uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

// The radical inverse of `index` in `base`: the Halton sequence's coordinate.
double RadicalInverse(std::uint64_t index, int base) {
  double inverse = 0.0, digit = 1.0 / base;
  for (; index > 0; index /= base, digit /= base) inverse += digit * (index % base);
  return inverse;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};

// Higher is worse: failed runs first, then by how far they ended from the truth.
double Badness(const ResultRow& row) {
  return (row.succeeded ? 0.0 : 100.0) + std::min(row.final_position_error_m, 99.0);
}

class CaseProbe {
 public:
  CaseProbe(const Suite& suite, int case_index)
      : suite_(suite), case_index_(case_index), runner_(suite) {
    const SuiteCase& c = suite.cases[case_index];
    for (const TransformSpec& t : c.transforms) {
      const TransformSchema* schema = FindTransform(t.name);
      for (const SweptParam& p : t.params) {
        if (p.values.size() < 2 || p.values[0].numbers.size() != 1) continue;
        SearchDimension d{.transform = t.name, .param = p.name};
        d.min = d.max = p.values[0].numbers[0];
        for (const ParamValue& v : p.values) {
          d.min = std::min(d.min, v.numbers[0]);
          d.max = std::max(d.max, v.numbers[0]);
        }
        for (const ParamSchema& s : schema->params) {
          if (s.name == p.name) d.integer = s.type == ParamType::kInteger;
        }
        dimensions_.push_back(d);
      }
    }
  }

  const std::vector<SearchDimension>& dimensions() const { return dimensions_; }

  std::vector<double> Snap(std::vector<double> point) const {
    for (size_t d = 0; d < point.size(); ++d) {
      point[d] = std::clamp(point[d], dimensions_[d].min, dimensions_[d].max);
      if (dimensions_[d].integer) point[d] = std::round(point[d]);
    }
    return point;
  }

  RunSpec Spec(const std::vector<double>& point) {
    const SuiteCase& c = suite_.cases[case_index_];
    RunSpec spec{.index = runs_,
                 .case_index = case_index_,
                 .seed = c.seeds.front(),
                 .first_frame = c.run.first_frames.front()};
    size_t k = 0;
    for (const TransformSpec& t : c.transforms) {
      TransformCall call{.name = t.name};
      for (const SweptParam& p : t.params) {
        ParamValue value = p.values.front();
        if (p.values.size() > 1 && p.values[0].numbers.size() == 1) {
          value = ParamValue{.numbers = {point[k++]}};
          if (!spec.label.empty()) spec.label += " ";
          spec.label += t.name + "." + p.name + "=" + value.Label();
        }
        call.params.emplace_back(p.name, value);
      }
      spec.calls.push_back(std::move(call));
    }
    return spec;
  }

  // Runs are deterministic, so a point drawn again is looked up rather than rerun (the
  // cross-entropy rounds draw integer points repeatedly).
  ResultRow Evaluate(const std::vector<double>& point, const fs::path* failures = nullptr) {
    if (!failures) {
      for (const auto& [p, row] : memo_) {
        if (p == point) return row;
      }
    }
    const RunSpec spec = Spec(point);
    ++runs_;
    const ResultRow row = runner_.Run(spec, failures).front();
    if (!failures) memo_.emplace_back(point, row);
    return row;
  }

  ResultRow Confirm(const RunSpec& spec, const fs::path& scene, const fs::path* map_scene) {
    ++runs_;
    return runner_.RunFiles(spec, scene, map_scene).front();
  }

  int runs() const { return runs_; }

 private:
  const Suite& suite_;
  int case_index_;
  SuiteRunner runner_;
  std::vector<SearchDimension> dimensions_;
  std::vector<std::pair<std::vector<double>, ResultRow>> memo_;
  int runs_ = 0;
};

std::vector<std::vector<double>> CrossEntropyRound(const std::vector<SearchSample>& so_far,
                                                   const std::vector<SearchDimension>& dims, int n,
                                                   std::mt19937_64& rng) {
  std::vector<std::vector<double>> points;
  if (so_far.empty()) {
    for (int i = 0; i < n; ++i) {
      std::vector<double> p;
      for (const SearchDimension& d : dims) p.push_back(d.min + Uniform(rng) * (d.max - d.min));
      points.push_back(p);
    }
    return points;
  }
  std::vector<const SearchSample*> ranked;
  for (const SearchSample& s : so_far) ranked.push_back(&s);
  std::stable_sort(ranked.begin(), ranked.end(), [](const SearchSample* a, const SearchSample* b) {
    return Badness(a->row) > Badness(b->row);
  });
  const size_t elites = std::max<size_t>(2, ranked.size() / 4);
  std::normal_distribution<double> standard(0.0, 1.0);
  std::vector<double> mean(dims.size(), 0.0), sd(dims.size(), 0.0);
  for (size_t d = 0; d < dims.size(); ++d) {
    for (size_t e = 0; e < elites && e < ranked.size(); ++e) mean[d] += ranked[e]->point[d];
    mean[d] /= static_cast<double>(std::min(elites, ranked.size()));
    for (size_t e = 0; e < elites && e < ranked.size(); ++e) {
      sd[d] += std::pow(ranked[e]->point[d] - mean[d], 2);
    }
    // A floor keeps the search from collapsing onto one point before the budget is spent.
    sd[d] = std::max(std::sqrt(sd[d] / std::min(elites, ranked.size())),
                     0.05 * (dims[d].max - dims[d].min));
  }
  for (int i = 0; i < n; ++i) {
    std::vector<double> p;
    for (size_t d = 0; d < dims.size(); ++d) p.push_back(mean[d] + sd[d] * standard(rng));
    points.push_back(p);
  }
  return points;
}

std::string PointText(const std::vector<SearchDimension>& dims, const std::vector<double>& p) {
  std::string out;
  for (size_t d = 0; d < dims.size(); ++d) {
    if (d > 0) out += " ";
    out += dims[d].transform + "." + dims[d].param + "=" + scenes::FormatNumber(p[d]);
  }
  return out;
}

}  // namespace

Sampler ParseSampler(const std::string& text, const std::string& flag) {
  if (text == "random") return Sampler::kRandom;
  if (text == "halton") return Sampler::kHalton;
  if (text == "cem") return Sampler::kCrossEntropy;
  throw InputError(
      Problem{.key = flag, .value = text, .expected = "expected random, halton or cem"});
}

namespace {

// The index of case `name` (the first if empty), after checking the options; InputError naming
// every problem otherwise.
int CheckedCase(const Suite& suite, const std::string& name, const SearchOptions& options) {
  std::vector<Problem> problems;
  if (options.budget < 1) {
    problems.push_back(
        {.key = "--budget", .value = std::to_string(options.budget), .expected = "must be >= 1"});
  }
  if (options.max_failures < 1) {
    problems.push_back({.key = "SearchOptions.max_failures",
                        .value = std::to_string(options.max_failures),
                        .expected = "must be >= 1"});
  }
  int index = name.empty() ? 0 : -1;
  for (size_t c = 0; c < suite.cases.size() && index < 0; ++c) {
    if (suite.cases[c].name == name) index = static_cast<int>(c);
  }
  if (index < 0) {
    std::string names;
    for (const SuiteCase& c : suite.cases) {
      if (!names.empty()) names += ", ";
      names += c.name;
    }
    problems.push_back(
        {.key = "--case", .value = name, .expected = "expected a case of the suite: " + names});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return index;
}

void Sample(CaseProbe& probe, const SearchOptions& options, SearchResult& result) {
  const std::vector<SearchDimension>& dims = result.dimensions;
  std::mt19937_64 rng(options.seed);
  const std::uint64_t halton_shift = rng() % 997;
  while (static_cast<int>(result.samples.size()) < options.budget) {
    std::vector<std::vector<double>> points;
    const int left = options.budget - static_cast<int>(result.samples.size());
    if (options.sampler == Sampler::kCrossEntropy) {
      points = CrossEntropyRound(result.samples, dims,
                                 std::min(left, std::max(4, options.budget / 4)), rng);
    } else {
      std::vector<double> p;
      for (size_t d = 0; d < dims.size(); ++d) {
        const double u =
            options.sampler == Sampler::kHalton
                ? RadicalInverse(result.samples.size() + 1 + halton_shift, kPrimes[d % 12])
                : Uniform(rng);
        p.push_back(dims[d].min + u * (dims[d].max - dims[d].min));
      }
      points.push_back(p);
    }
    for (const std::vector<double>& raw : points) {
      const std::vector<double> p = probe.Snap(raw);
      result.samples.push_back({.point = p, .row = probe.Evaluate(p)});
      if (options.progress) {
        options.progress("sample", static_cast<int>(result.samples.size()), options.budget);
      }
    }
  }
}

// Per dimension, bisection between the range's minimum and the failing value: the smallest
// value that still fails (the runs are taken to fail monotonically in each parameter).
std::vector<double> Shrink(CaseProbe& probe, const std::vector<SearchDimension>& dims,
                           std::vector<double> point) {
  for (size_t d = 0; d < dims.size(); ++d) {
    std::vector<double> at_min = point;
    at_min[d] = dims[d].min;
    if (at_min == point) continue;
    if (!probe.Evaluate(at_min).succeeded) {
      point = at_min;
      continue;
    }
    double passes = dims[d].min, fails = point[d];
    const double tolerance = dims[d].integer ? 1.0 : 0.02 * (dims[d].max - dims[d].min);
    while (fails - passes > tolerance + 1e-12) {
      std::vector<double> mid = point;
      mid[d] = 0.5 * (passes + fails);
      mid = probe.Snap(mid);
      if (mid[d] == passes || mid[d] == fails) break;
      if (probe.Evaluate(mid).succeeded) {
        passes = mid[d];
      } else {
        fails = mid[d];
      }
    }
    point[d] = fails;
  }
  return point;
}

// The shrunk failure written to `dir` with its rerun command, then rerun from the written files.
FoundFailure WriteAndConfirm(CaseProbe& probe, const std::vector<double>& found,
                             const std::vector<double>& shrunk, const fs::path& dir) {
  fs::remove_all(dir);
  FoundFailure failure{.found = found, .shrunk = shrunk};
  const RunSpec spec = probe.Spec(shrunk);
  failure.row = probe.Evaluate(shrunk, &dir);
  failure.dir = FailureDir(dir, spec.index, failure.row.detector);
  failure.rerun = ReadRerunCommand(failure.dir);
  if (!failure.row.succeeded) {
    const fs::path map_scene = failure.dir / "map_scene.yaml";
    const bool mismatch = fs::exists(map_scene);
    failure.confirmation =
        probe.Confirm(spec, failure.dir / "scene.yaml", mismatch ? &map_scene : nullptr);
    failure.confirmed = !failure.confirmation.succeeded;
  }
  return failure;
}

void WriteSearchCsvs(const fs::path& out, const SearchResult& result) {
  const std::vector<SearchDimension>& dims = result.dimensions;
  std::ofstream samples(out / "samples.csv");
  samples << "sample,params,succeeded,final_position_error_m,outcome\n";
  for (size_t i = 0; i < result.samples.size(); ++i) {
    const ResultRow& r = result.samples[i].row;
    samples << i << "," << PointText(dims, result.samples[i].point) << ","
            << (r.succeeded ? "true" : "false") << "," << r.final_position_error_m << ","
            << r.outcome << "\n";
  }
  std::ofstream failures(out / "failures.csv");
  failures << "failure,found,shrunk,outcome,confirmed,dir,rerun\n";
  for (size_t f = 0; f < result.failures.size(); ++f) {
    const FoundFailure& x = result.failures[f];
    failures << f + 1 << "," << PointText(dims, x.found) << "," << PointText(dims, x.shrunk) << ","
             << x.row.outcome << "," << (x.confirmed ? "true" : "false") << "," << x.dir.string()
             << ",\"" << x.rerun << "\"\n";
  }
  if (!samples || !failures) throw std::runtime_error("cannot write " + out.string());
}

}  // namespace

SearchResult SearchFailures(const Suite& suite, const std::string& case_name, const fs::path& out,
                            const SearchOptions& options) {
  const int case_index = CheckedCase(suite, case_name, options);
  CaseProbe probe(suite, case_index);
  SearchResult result{.case_name = suite.cases[case_index].name, .dimensions = probe.dimensions()};
  if (result.dimensions.empty()) {
    throw InputError(Problem{.file = suite.file.string(),
                             .line = suite.cases[case_index].line,
                             .key = "cases." + result.case_name + ".transforms",
                             .expected = "expected a swept numeric parameter to search over"});
  }
  fs::create_directories(out);
  Sample(probe, options, result);
  // Distinct failing points, in the order found.
  std::vector<const SearchSample*> failing;
  for (const SearchSample& s : result.samples) {
    if (s.row.succeeded) continue;
    const bool seen = std::any_of(failing.begin(), failing.end(),
                                  [&](const SearchSample* f) { return f->point == s.point; });
    if (!seen) failing.push_back(&s);
  }
  if (static_cast<int>(failing.size()) > options.max_failures) failing.resize(options.max_failures);
  for (size_t f = 0; f < failing.size(); ++f) {
    const std::vector<double> shrunk = Shrink(probe, result.dimensions, failing[f]->point);
    // Failures found apart often shrink to the same point: each is written once.
    const bool again = std::any_of(result.failures.begin(), result.failures.end(),
                                   [&](const FoundFailure& x) { return x.shrunk == shrunk; });
    if (!again) {
      const fs::path dir = out / ("failure_" + std::to_string(result.failures.size() + 1));
      result.failures.push_back(WriteAndConfirm(probe, failing[f]->point, shrunk, dir));
    }
    if (options.progress) {
      options.progress("shrink", static_cast<int>(f) + 1, static_cast<int>(failing.size()));
    }
  }
  result.runs = probe.runs();
  WriteSearchCsvs(out, result);
  return result;
}

std::string SearchReport(const SearchResult& r) {
  std::ostringstream out;
  int failed = 0;
  for (const SearchSample& s : r.samples) failed += !s.row.succeeded;
  out << "case " << r.case_name << ": " << r.samples.size() << " samples over";
  for (const SearchDimension& d : r.dimensions) {
    out << " " << d.transform << "." << d.param << " in [" << d.min << ", " << d.max << "]";
  }
  out << "; " << failed << " failed; " << r.runs << " runs in all\n";
  for (size_t f = 0; f < r.failures.size(); ++f) {
    const FoundFailure& x = r.failures[f];
    out << "failure " << f + 1 << ": found at " << PointText(r.dimensions, x.found)
        << ", shrunk to " << PointText(r.dimensions, x.shrunk) << " (" << x.row.outcome
        << ", final error " << x.row.final_position_error_m << " m); rerun of the written scene "
        << (x.confirmed ? "fails again" : "does NOT fail") << "\n  " << x.rerun << "\n";
  }
  return out.str();
}

}  // namespace semloc::stress
