#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "stress/results_table.h"
#include "stress/suite.h"

namespace semloc::stress {

// How SearchFailures draws points of a case's parameter box (anchor: VerifAI's samplers).
enum class Sampler {
  kRandom,        // independent uniform draws.
  kHalton,        // the Halton low-discrepancy sequence (bases 2, 3, 5, ...), shifted by the seed.
  kCrossEntropy,  // rounds of Gaussian draws refitted to the worst quarter (the cross-entropy
                  // method, Rubinstein 1999), starting uniform.
};
// "random" | "halton" | "cem"; throws InputError naming `flag` otherwise.
Sampler ParseSampler(const std::string& text, const std::string& flag = "--sampler");

struct SearchOptions {
  Sampler sampler = Sampler::kCrossEntropy;
  int budget = 24;         // sampled runs, >= 1 (the shrinking and the confirmations come on top).
  std::uint64_t seed = 1;  // seeds the sampler (the runs take the case's first seed).
  int max_failures = 3;    // distinct failures shrunk and written, >= 1.
  // Called as the search goes: ("sample", done, budget), ("shrink", done, failures).
  std::function<void(const std::string& stage, int done, int total)> progress;
};

// One searched parameter: a swept parameter of the case, over [min, max] of its listed values.
struct SearchDimension {
  std::string transform;
  std::string param;
  double min = 0.0;
  double max = 0.0;
  bool integer = false;
};

struct SearchSample {
  std::vector<double> point;  // one value per dimension.
  ResultRow row;              // the case's first detector's run.
};

struct FoundFailure {
  std::vector<double> found;   // where the sampler found it.
  std::vector<double> shrunk;  // the smallest perturbation that still fails.
  ResultRow row;               // the shrunk run.
  std::filesystem::path dir;   // its scene.yaml (map_scene.yaml), rerun.sh, report/.
  std::string rerun;           // the `semloc run` command.
  bool confirmed = false;      // rerunning the written scene failed again.
  ResultRow confirmation;      // that rerun's row.
};

struct SearchResult {
  std::string case_name;
  std::vector<SearchDimension> dimensions;
  std::vector<SearchSample> samples;
  std::vector<FoundFailure> failures;
  int runs = 0;  // closed-loop runs in all, shrinking and confirmations included.
};

// Searches case `case_name` (empty: the first) of `suite` for failing runs: the sampler draws
// `budget` points of the box of its swept numeric parameters (integers rounded) and runs each
// with the case's first seed and start frame. Each distinct failing point is shrunk, one
// dimension at a time towards its range's minimum by bisection, to the smallest values that
// still fail (fewest landmarks removed, least slip, ...); its scene files and rerun command are
// written to out/failure_K/, and the written scene is rerun from disk to confirm it fails.
// Writes out/samples.csv and out/failures.csv. Throws InputError for an unknown case, a case
// without a swept numeric parameter or bad options.
SearchResult SearchFailures(const Suite& suite, const std::string& case_name,
                            const std::filesystem::path& out, const SearchOptions& options = {});

// A Markdown summary of a search: the box, the failure count per sampler stage, each failure
// found and shrunk, and whether its rerun confirmed it.
std::string SearchReport(const SearchResult& result);

}  // namespace semloc::stress
