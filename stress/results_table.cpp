#include "stress/results_table.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace semloc::stress {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kColumns = {
    "run",
    "suite",
    "case",
    "group",
    "params",
    "detector",
    "localizer",
    "scene",
    "particles",
    "steps",
    "seed",
    "first_frame",
    "kidnap_step",
    "mismatch",
    "succeeded",
    "converged_step",
    "final_position_error_m",
    "final_heading_error_deg",
    "mean_position_error_after_convergence_m",
    "reconverged_step",
    "ambiguous_fraction",
    "ambiguous_steps",
    "oracle_ambiguous_until",
    "max_alias_spread_m",
    "mean_far_aliases",
    "covered_steps",
    "overconfident_steps",
    "mode_coverage",
    "overconfidence",
    "time_to_disambiguate",
    "outcome",
};

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

template <typename T>
std::string Maybe(const std::optional<T>& value, int decimals = 4) {
  if (!value) return "";
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(*value);
  } else {
    return Fixed(*value, decimals);
  }
}

std::string Quoted(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

// Reads the cells of one row in column order; the first bad cell throws.
class CellReader {
 public:
  CellReader(const std::vector<std::string>& cells, const std::string& file, int line)
      : cells_(cells), file_(file), line_(line) {}

  const std::string& Text() { return cells_.at(next_++); }
  template <typename T>
  T Number() {
    const std::string& cell = Text();
    std::istringstream in(cell);
    T value{};
    in >> value;
    if (cell.empty() || !in || !in.eof()) Fail(cell, "a number");
    return value;
  }
  template <typename T>
  std::optional<T> Optional() {
    if (cells_.at(next_).empty()) {
      ++next_;
      return std::nullopt;
    }
    return Number<T>();
  }
  bool Bool() {
    const std::string& cell = Text();
    if (cell != "true" && cell != "false") Fail(cell, "true or false");
    return cell == "true";
  }

 private:
  [[noreturn]] void Fail(const std::string& cell, const std::string& expected) {
    throw InputError(Problem{.file = file_,
                             .line = line_,
                             .key = kColumns.at(next_ - 1),
                             .value = cell,
                             .expected = "expected " + expected});
  }
  const std::vector<std::string>& cells_;
  std::string file_;
  int line_;
  size_t next_ = 0;
};

}  // namespace

std::optional<double> ResultRow::mode_coverage() const {
  if (!covered_steps || ambiguous_steps == 0) return std::nullopt;
  return static_cast<double>(*covered_steps) / ambiguous_steps;
}

std::optional<double> ResultRow::overconfidence() const {
  if (!overconfident_steps || ambiguous_steps == 0) return std::nullopt;
  return static_cast<double>(*overconfident_steps) / ambiguous_steps;
}

std::string ResultsCsvHeader() {
  std::string out;
  for (const std::string& c : kColumns) {
    if (!out.empty()) out += ",";
    out += c;
  }
  return out;
}

std::string ToCsvLine(const ResultRow& r) {
  const std::vector<std::string> cells = {
      std::to_string(r.run),
      Quoted(r.suite),
      Quoted(r.case_name),
      std::to_string(r.group),
      Quoted(r.params),
      Quoted(r.detector),
      Quoted(r.localizer),
      Quoted(r.scene),
      std::to_string(r.particles),
      std::to_string(r.steps),
      std::to_string(r.seed),
      std::to_string(r.first_frame),
      Maybe(r.kidnap_step),
      r.mismatch ? "true" : "false",
      r.succeeded ? "true" : "false",
      Maybe(r.converged_step),
      Fixed(r.final_position_error_m, 4),
      Fixed(r.final_heading_error_deg, 3),
      Maybe(r.mean_position_error_after_convergence_m),
      Maybe(r.reconverged_step),
      Fixed(r.ambiguous_fraction, 4),
      std::to_string(r.ambiguous_steps),
      std::to_string(r.oracle_ambiguous_until),
      Fixed(r.max_alias_spread_m, 3),
      Fixed(r.mean_far_aliases, 4),
      Maybe(r.covered_steps),
      Maybe(r.overconfident_steps),
      Maybe(r.mode_coverage()),
      Maybe(r.overconfidence()),
      Maybe(r.time_to_disambiguate),
      Quoted(r.outcome),
  };
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out += ",";
    out += cells[i];
  }
  return out;
}

std::vector<ResultRow> ReadResultsCsv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(Problem{.file = path.string(), .expected = "cannot read results.csv"});
  }
  std::string line;
  if (!std::getline(in, line) || line != ResultsCsvHeader()) {
    throw InputError(Problem{.file = path.string(),
                             .line = 1,
                             .value = line.substr(0, 60),
                             .expected = "expected the results.csv header " + ResultsCsvHeader()});
  }
  std::vector<ResultRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != kColumns.size()) {
      throw InputError(Problem{.file = path.string(),
                               .line = number,
                               .value = std::to_string(cells.size()) + " cells",
                               .expected = std::to_string(kColumns.size()) + " cells"});
    }
    CellReader read(cells, path.string(), number);
    ResultRow r;
    r.run = read.Number<int>();
    r.suite = read.Text();
    r.case_name = read.Text();
    r.group = read.Number<int>();
    r.params = read.Text();
    r.detector = read.Text();
    r.localizer = read.Text();
    r.scene = read.Text();
    r.particles = read.Number<int>();
    r.steps = read.Number<int>();
    r.seed = read.Number<std::uint64_t>();
    r.first_frame = read.Number<int>();
    r.kidnap_step = read.Optional<int>();
    r.mismatch = read.Bool();
    r.succeeded = read.Bool();
    r.converged_step = read.Optional<int>();
    r.final_position_error_m = read.Number<double>();
    r.final_heading_error_deg = read.Number<double>();
    r.mean_position_error_after_convergence_m = read.Optional<double>();
    r.reconverged_step = read.Optional<int>();
    r.ambiguous_fraction = read.Number<double>();
    r.ambiguous_steps = read.Number<int>();
    r.oracle_ambiguous_until = read.Number<int>();
    r.max_alias_spread_m = read.Number<double>();
    r.mean_far_aliases = read.Number<double>();
    r.covered_steps = read.Optional<int>();
    r.overconfident_steps = read.Optional<int>();
    read.Optional<double>();  // mode_coverage and overconfidence follow from the counts.
    read.Optional<double>();
    r.time_to_disambiguate = read.Optional<int>();
    r.outcome = read.Text();
    rows.push_back(std::move(r));
  }
  return rows;
}

void WriteResultsCsv(const fs::path& path, const std::vector<ResultRow>& rows) {
  // Written aside and renamed, so a results.csv on disk is always a whole one.
  const fs::path partial = path.string() + ".partial";
  std::ofstream out(partial, std::ios::binary);
  out << ResultsCsvHeader() << "\n";
  for (const ResultRow& r : rows) out << ToCsvLine(r) << "\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write " + partial.string());
  fs::rename(partial, path);
}

}  // namespace semloc::stress
