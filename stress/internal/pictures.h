#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/object_map.h"
#include "core/pose2.h"
#include "localization/floor_plan.h"
#include "stress/ambiguity_oracle.h"
#include "stress/results_table.h"

namespace semloc::stress::internal {

// The floor plan (free floor light), the map's landmarks by class, the true path (green), every
// step's far aliases of that frame alone (orange) and those its history cannot rule out (red,
// with a heading tick). Throws std::runtime_error if the PNG cannot be written.
void WriteAliasMap(const std::filesystem::path& path, const localization::FloorPlan& plan,
                   const ObjectMap& map, const std::vector<Pose2>& truth,
                   const PathAmbiguitySummary& oracle);

// Success rate and mode coverage (mean over the rows with each value, per detector) against one
// swept parameter of a case: `values` are the parameter's numeric values in `rows`' params
// labels ("name=value"). Throws std::runtime_error if the PNG cannot be written.
void WriteSweepPlot(const std::filesystem::path& path, const std::string& title,
                    const std::string& param, const std::vector<const ResultRow*>& rows);

}  // namespace semloc::stress::internal
