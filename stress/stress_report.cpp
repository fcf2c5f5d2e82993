#include "stress/stress_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"
#include "harness/html_report.h"
#include "stress/internal/pictures.h"
#include "stress/run_metrics.h"
#include "stress/stress_runner.h"

namespace semloc::stress {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string Fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

ordered_json Maybe(const std::optional<double>& v) {
  return v ? ordered_json(std::round(*v * 1e4) / 1e4) : ordered_json(nullptr);
}

void Check(GroupSummary& g, const std::string& name, const std::optional<double>& bound,
           const std::optional<double>& measured, bool is_min) {
  if (!bound) return;
  const bool passed =
      measured ? (is_min ? *measured >= *bound - 1e-12 : *measured <= *bound + 1e-12) : !is_min;
  g.checks.push_back({.name = name, .bound = *bound, .measured = measured, .passed = passed});
}

// The swept parameter names of a case ("transform.param"), in order.
std::vector<std::string> SweptNames(const SuiteCase& c) {
  std::vector<std::string> names;
  for (const TransformSpec& t : c.transforms) {
    for (const SweptParam& p : t.params) {
      if (p.values.size() > 1 && !p.values[0].numbers.empty())
        names.push_back(t.name + "." + p.name);
    }
  }
  return names;
}

}  // namespace

bool GroupSummary::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const auto& c) { return c.passed; });
}

StressSummary Summarize(const Suite& suite, const std::vector<ResultRow>& rows) {
  std::map<std::string, const SuiteCase*> cases;
  for (const SuiteCase& c : suite.cases) cases[c.name] = &c;
  std::vector<GroupSummary> groups;
  std::map<std::tuple<std::string, int, std::string>, size_t> index;
  std::vector<std::vector<const ResultRow*>> members;
  for (const ResultRow& r : rows) {
    const auto key = std::make_tuple(r.case_name, r.group, r.detector);
    auto found = index.find(key);
    if (found == index.end()) {
      found = index.emplace(key, groups.size()).first;
      groups.push_back(
          {.case_name = r.case_name, .group = r.group, .params = r.params, .detector = r.detector});
      members.emplace_back();
    }
    members[found->second].push_back(&r);
  }
  StressSummary summary;
  for (size_t i = 0; i < groups.size(); ++i) {
    GroupSummary& g = groups[i];
    std::vector<double> converged;
    int successes = 0, covered = 0, overconfident = 0, with_modes = 0;
    double ambiguous_fraction = 0.0;
    for (const ResultRow* r : members[i]) {
      ++g.runs;
      successes += r->succeeded;
      if (r->converged_step) converged.push_back(*r->converged_step);
      if (r->covered_steps) {
        ++with_modes;
        covered += *r->covered_steps;
        overconfident += *r->overconfident_steps;
        g.ambiguous_steps += r->ambiguous_steps;
      }
      ambiguous_fraction += r->ambiguous_fraction;
      g.max_alias_spread_m = std::max(g.max_alias_spread_m, r->max_alias_spread_m);
      const std::optional<Outcome> o = ParseOutcome(r->outcome);
      g.world_ambiguous += o == Outcome::kWorldAmbiguous;
      g.chose_wrongly += o == Outcome::kChoseWrongly;
      g.lost += o == Outcome::kLost;
      if (!r->succeeded) g.failed_runs.push_back(r->run);
    }
    g.success_rate = static_cast<double>(successes) / g.runs;
    g.ambiguous_fraction = ambiguous_fraction / g.runs;
    if (!converged.empty()) {
      std::sort(converged.begin(), converged.end());
      const size_t n = converged.size();
      g.median_converged_step =
          n % 2 ? converged[n / 2] : 0.5 * (converged[n / 2 - 1] + converged[n / 2]);
    }
    if (with_modes > 0 && g.ambiguous_steps > 0) {
      g.mode_coverage = static_cast<double>(covered) / g.ambiguous_steps;
      g.overconfidence = static_cast<double>(overconfident) / g.ambiguous_steps;
    }
    const Expectations& e = cases.at(g.case_name)->expect;
    Check(g, "min_success_rate", e.min_success_rate, g.success_rate, true);
    Check(g, "max_median_converged_step", e.max_median_converged_step, g.median_converged_step,
          false);
    if (e.max_median_converged_step && !g.median_converged_step) g.checks.back().passed = false;
    Check(g, "min_mode_coverage", e.min_mode_coverage, g.mode_coverage, true);
    // No ambiguous step: nothing to cover, which meets the expectation.
    if (e.min_mode_coverage && g.ambiguous_steps == 0) g.checks.back().passed = true;
    Check(g, "max_overconfidence", e.max_overconfidence, g.overconfidence, false);
    Check(g, "max_lost_rate", e.max_lost_rate, static_cast<double>(g.lost) / g.runs, false);
    Check(g, "max_wrong_choice_rate", e.max_wrong_choice_rate,
          static_cast<double>(g.chose_wrongly) / g.runs, false);
    Check(g, "max_world_ambiguous_rate", e.max_world_ambiguous_rate,
          static_cast<double>(g.world_ambiguous) / g.runs, false);
    summary.failed_groups += g.passed() ? 0 : 1;
  }
  summary.groups = std::move(groups);
  return summary;
}

StressSummary WriteStressReport(const Suite& suite, const std::vector<ResultRow>& rows,
                                const fs::path& out, double wall_s) {
  const StressSummary summary = Summarize(suite, rows);
  ordered_json groups = ordered_json::array();
  std::ostringstream cases_xml;
  int failures = 0;
  for (const GroupSummary& g : summary.groups) {
    ordered_json checks = ordered_json::array();
    std::string measured;
    for (const ExpectationCheck& c : g.checks) {
      checks.push_back({{"name", c.name},
                        {"bound", c.bound},
                        {"measured", Maybe(c.measured)},
                        {"passed", c.passed}});
      if (!c.passed) {
        measured += c.name + " " + Fixed(c.bound, 3) + ": measured " +
                    (c.measured ? Fixed(*c.measured, 3) : std::string("nothing")) + "\n";
      }
    }
    groups.push_back({{"case", g.case_name},
                      {"group", g.group},
                      {"params", g.params},
                      {"detector", g.detector},
                      {"runs", g.runs},
                      {"success_rate", Maybe(g.success_rate)},
                      {"median_converged_step", Maybe(g.median_converged_step)},
                      {"mode_coverage", Maybe(g.mode_coverage)},
                      {"overconfidence", Maybe(g.overconfidence)},
                      {"ambiguous_steps", g.ambiguous_steps},
                      {"ambiguous_fraction", Maybe(g.ambiguous_fraction)},
                      {"max_alias_spread_m", Maybe(g.max_alias_spread_m)},
                      {"failures",
                       {{"world_ambiguous", g.world_ambiguous},
                        {"filter_chose_wrongly", g.chose_wrongly},
                        {"lost", g.lost}}},
                      {"checks", checks},
                      {"passed", g.passed()}});
    const std::string name =
        (g.params.empty() ? std::string("default") : g.params) + " / " + g.detector;
    cases_xml << "    <testcase classname=\"" << harness::HtmlEscape(suite.name + "." + g.case_name)
              << "\" name=\"" << harness::HtmlEscape(name) << "\">\n";
    if (!g.passed()) {
      ++failures;
      std::string detail = measured + "success rate " + Fixed(g.success_rate, 3) + " over " +
                           std::to_string(g.runs) +
                           " runs; failures: " + std::to_string(g.world_ambiguous) +
                           " world ambiguous, " + std::to_string(g.chose_wrongly) +
                           " filter chose wrongly, " + std::to_string(g.lost) + " lost\n";
      for (const ResultRow& r : rows) {
        if (r.case_name != g.case_name || r.group != g.group || r.detector != g.detector ||
            r.succeeded) {
          continue;
        }
        const std::string rerun = ReadRerunCommand(FailureDir(out / "failures", r.run, r.detector));
        if (!rerun.empty()) detail += "rerun (" + r.outcome + "): " + rerun + "\n";
      }
      std::string first_line = measured.substr(0, measured.find('\n'));
      cases_xml << "      <failure message=\"" << harness::HtmlEscape(first_line)
                << "\" type=\"expectation\">" << harness::HtmlEscape(detail) << "</failure>\n";
    }
    cases_xml << "    </testcase>\n";
  }
  std::ostringstream junit;
  junit << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites name=\"semloc-stress\" tests=\"" << summary.groups.size()
        << "\" failures=\"" << failures << "\">\n"
        << "  <testsuite name=\"" << harness::HtmlEscape(suite.name) << "\" tests=\""
        << summary.groups.size() << "\" failures=\"" << failures << "\" errors=\"0\">\n"
        << cases_xml.str() << "  </testsuite>\n</testsuites>\n";
  WriteTextFile(out / "junit.xml", junit.str());

  // Pictures against every swept parameter.
  for (const SuiteCase& c : suite.cases) {
    std::vector<const ResultRow*> mine;
    for (const ResultRow& r : rows) {
      if (r.case_name == c.name) mine.push_back(&r);
    }
    for (const std::string& param : SweptNames(c)) {
      fs::create_directories(out / "sweeps");
      internal::WriteSweepPlot(out / "sweeps" / (c.name + "_" + param + ".png"),
                               suite.name + " / " + c.name, param, mine);
    }
  }
  ordered_json json = {{"suite", suite.name},
                       {"runs", rows.size()},
                       {"groups", summary.groups.size()},
                       {"failed_groups", summary.failed_groups},
                       {"passed", summary.passed()},
                       {"wall_s", std::round(wall_s * 10.0) / 10.0},
                       {"seed_groups", groups}};
  WriteTextFile(out / "summary.json", json.dump(1) + "\n");
  return summary;
}

StressSummary MergeShards(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty())
    throw InputError("semloc stress merge: no shard folders: expected one or more");
  std::optional<std::string> suite_path, suite_text;
  std::optional<int> count;
  std::set<int> seen;
  std::vector<ResultRow> rows;
  double wall_s = 0.0;
  for (const fs::path& dir : shards) {
    std::error_code same_error;
    if (fs::exists(out, same_error) && fs::equivalent(dir, out, same_error)) {
      throw InputError(Problem{.key = "--out",
                               .value = out.string(),
                               .expected = "expected a folder other than the shards'"});
    }
  }
  // A previous report in `out` must not mix with this one (its failures, above all).
  std::error_code clear_error;
  for (const char* stale : {"failures", "aliases", "sweeps"})
    fs::remove_all(out / stale, clear_error);
  for (const char* stale : {"results.csv", "summary.json", "junit.xml"}) {
    fs::remove(out / stale, clear_error);
  }
  for (const fs::path& dir : shards) {
    const fs::path file = dir / "shard.json";
    ordered_json shard;
    try {
      shard = ordered_json::parse(ReadTextFile(file));
    } catch (const std::exception&) {
      throw InputError(Problem{.file = file.string(),
                               .expected = "expected a shard.json written by semloc stress"});
    }
    const std::string spec = shard.value("shard", "");
    const std::size_t slash = spec.find('/');
    const int index = slash == std::string::npos ? 0 : std::atoi(spec.substr(0, slash).c_str());
    const int n = slash == std::string::npos ? 0 : std::atoi(spec.substr(slash + 1).c_str());
    if (!suite_path) {
      suite_path = shard.value("suite", "");
      suite_text = shard.value("suite_text", "");
      count = n;
    }
    if (shard.value("suite_text", "") != *suite_text || n != *count) {
      throw InputError(Problem{.file = file.string(),
                               .key = "shard",
                               .value = spec,
                               .expected = "expected a shard of the same suite, run as one of " +
                                           std::to_string(*count) + " shards"});
    }
    if (!seen.insert(index).second) {
      throw InputError(Problem{.file = file.string(),
                               .key = "shard",
                               .value = spec,
                               .expected = "expected each shard once"});
    }
    for (ResultRow& r : ReadResultsCsv(dir / "results.csv")) rows.push_back(std::move(r));
    wall_s += shard.value("wall_s", 0.0);
    for (const char* sub : {"failures", "aliases"}) {
      std::error_code error;
      if (fs::exists(dir / sub, error)) {
        fs::create_directories(out / sub);
        fs::copy(dir / sub, out / sub,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      }
    }
  }
  if (static_cast<int>(seen.size()) != *count) {
    std::string missing;
    for (int i = 1; i <= *count; ++i) {
      if (seen.count(i)) continue;
      if (!missing.empty()) missing += ", ";
      missing += std::to_string(i);
    }
    throw InputError(Problem{.key = "shards",
                             .value = std::to_string(seen.size()) + " of " + std::to_string(*count),
                             .expected = "expected every shard; missing " + missing});
  }
  if (ReadTextFile(*suite_path) != *suite_text) {
    throw InputError(
        Problem{.file = *suite_path,
                .expected = "expected the suite file as the shards ran it (it changed since)"});
  }
  const Suite suite = LoadSuite(*suite_path);
  // A shard holds whole runs with their detectors' rows in suite order: sorting by run alone
  // restores one process's order.
  std::stable_sort(rows.begin(), rows.end(),
                   [](const ResultRow& a, const ResultRow& b) { return a.run < b.run; });
  fs::create_directories(out);
  WriteResultsCsv(out / "results.csv", rows);
  return WriteStressReport(suite, rows, out, wall_s);
}

}  // namespace semloc::stress
