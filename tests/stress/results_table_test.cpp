// results.csv: rows read back write the same bytes (what merging shards relies on).
#include "stress/results_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace semloc::stress {
namespace {

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ResultsTable, RowsReadBackWriteTheSameBytes) {
  ResultRow a;
  a.run = 3;
  a.suite = "ci";
  a.case_name = "removed";
  a.params = "remove_landmarks.count=2 move_landmarks.distance_m=1.5";
  a.detector = "oracle";
  a.localizer = "pf";
  a.scene = "hall, \"main\"";  // quoted on the way out.
  a.particles = 2000;
  a.steps = 30;
  a.seed = 18446744073709551615ull;
  a.converged_step = 11;
  a.final_position_error_m = 0.123456;
  a.ambiguous_steps = 4;
  a.covered_steps = 3;
  a.overconfident_steps = 1;
  a.outcome = "ok";
  ResultRow b = a;
  b.run = 4;
  b.converged_step.reset();
  b.covered_steps.reset();
  b.overconfident_steps.reset();
  b.kidnap_step = 15;
  const auto path = std::filesystem::temp_directory_path() / "semloc_results_table_test.csv";
  WriteResultsCsv(path, {a, b});
  const std::string first = Read(path);
  const std::vector<ResultRow> rows = ReadResultsCsv(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].scene, a.scene);
  EXPECT_EQ(rows[0].seed, a.seed);
  EXPECT_DOUBLE_EQ(*rows[0].mode_coverage(), 0.75);
  EXPECT_DOUBLE_EQ(*rows[0].overconfidence(), 0.25);
  EXPECT_FALSE(rows[1].converged_step.has_value());
  EXPECT_FALSE(rows[1].mode_coverage().has_value());
  EXPECT_EQ(*rows[1].kidnap_step, 15);
  WriteResultsCsv(path, rows);
  EXPECT_EQ(Read(path), first);
}

TEST(ResultsTable, NamesTheFileLineAndColumnOfABadCell) {
  const auto path = std::filesystem::temp_directory_path() / "semloc_results_table_bad.csv";
  ResultRow a;
  WriteResultsCsv(path, {a});
  std::string text = Read(path);
  text.replace(text.find("\n0,") + 1, 1, "x");
  std::ofstream(path, std::ios::binary) << text;
  try {
    ReadResultsCsv(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("semloc_results_table_bad.csv:2: run = x"));
  }
}

}  // namespace
}  // namespace semloc::stress
