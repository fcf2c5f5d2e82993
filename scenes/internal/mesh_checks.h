#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"

namespace semloc::scenes::internal {

// Checks a mesh file before assimp reads it, for the formats whose reader trusts what the file
// declares: PLY and OFF element counts, OBJ indices, and the MTL files an OBJ names. Returns
// the problem, naming the file at fault (the mesh or one of its MTL files) and the line, when
// one fails; nullopt when all pass or the format has no such check. Throws InputError if a file
// the check reads is larger than kMaxTextFileBytes.
std::optional<Problem> CheckMeshFile(const std::filesystem::path& path);

}  // namespace semloc::scenes::internal
