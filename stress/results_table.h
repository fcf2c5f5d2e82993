#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace semloc::stress {

// One row of results.csv: one detector's run of one suite run (docs/stress.md lists the
// columns). Every field is deterministic for the suite and seed, so shards merged give the one
// run's file byte for byte (the timings go to summary.json instead). Optional fields are empty
// cells.
struct ResultRow {
  int run = 0;  // RunSpec::index.
  std::string suite;
  std::string case_name;
  int group = 0;
  std::string params;  // RunSpec::label.
  std::string detector;
  std::string localizer;
  std::string scene;  // the scene's name.
  int particles = 0;
  int steps = 0;
  std::uint64_t seed = 0;
  int first_frame = 0;
  std::optional<int> kidnap_step;
  bool mismatch = false;
  // metrics.json's fields.
  bool succeeded = false;
  std::optional<int> converged_step;
  double final_position_error_m = 0.0;
  double final_heading_error_deg = 0.0;
  std::optional<double> mean_position_error_after_convergence_m;
  std::optional<int> reconverged_step;
  // The oracle and the filter-side metrics (stress::RunAmbiguityMetrics).
  double ambiguous_fraction = 0.0;
  int ambiguous_steps = 0;
  int oracle_ambiguous_until = 0;
  double max_alias_spread_m = 0.0;
  double mean_far_aliases = 0.0;
  std::optional<int> covered_steps;  // empty without posterior modes (grid localizer).
  std::optional<int> overconfident_steps;
  std::optional<int> time_to_disambiguate;
  std::string outcome;  // ToString(Outcome).

  // covered / ambiguous steps, overconfident / ambiguous steps; nullopt when undefined.
  std::optional<double> mode_coverage() const;
  std::optional<double> overconfidence() const;
};

// The header line (no newline).
std::string ResultsCsvHeader();
// The row as a CSV line (no newline), numbers at fixed precision.
std::string ToCsvLine(const ResultRow& row);
// Reads results.csv. Throws InputError naming the file and line for a header or a row that does
// not parse.
std::vector<ResultRow> ReadResultsCsv(const std::filesystem::path& path);
// Writes `rows` (header first). Throws std::runtime_error if the file cannot be written.
void WriteResultsCsv(const std::filesystem::path& path, const std::vector<ResultRow>& rows);

}  // namespace semloc::stress
