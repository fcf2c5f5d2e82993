#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/multimodal_eval.h"
#include "multimodal/evaluation.h"

namespace semloc::harness::internal {

// Creates `out` and removes its `marker` file (summary.json, model.json), which is written
// last: present only when the outputs are complete. Throws std::runtime_error if `out` cannot
// be created.
void PrepareMultimodalOutputs(const std::filesystem::path& out,
                              const std::string& marker = "summary.json");

// max_f1.csv (`features,class,max_f1,delta`), max_f1_folds.csv, max_f1.md (Fig. 9's table),
// pr.csv, pr_curves.png (Fig. 8: image-only dashed blue, multi-modal solid red) and summary.json
// into `out`; curves[set][class] in the summary's row order. Throws std::runtime_error if a file
// cannot be written.
void WriteMultimodalOutputs(const std::filesystem::path& out, const MultimodalEvalSummary& summary,
                            const std::vector<std::vector<multimodal::PrCurve>>& curves);

}  // namespace semloc::harness::internal
