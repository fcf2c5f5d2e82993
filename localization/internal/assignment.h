#pragma once

#include <vector>

namespace semloc::localization::internal {

// Minimum-cost assignment of every row to a distinct column (rows <= cols), O(rows^2 cols)
// (Hungarian method with potentials). Returns the column of each row.
std::vector<int> AssignRows(const std::vector<std::vector<double>>& cost);

}  // namespace semloc::localization::internal
