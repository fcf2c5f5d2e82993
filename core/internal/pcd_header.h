#pragma once

#include <cstdint>
#include <filesystem>

namespace semloc::internal {

// What a checked PCD header declares.
struct PcdHeaderSize {
  std::uintmax_t width = 0;
  std::uintmax_t height = 0;
  std::uintmax_t data_offset = 0;  // bytes before the point data.
  int data_type = 0;               // as PCL numbers it: 0 ascii, 1 binary, 2 binary_compressed.
};

// Checks the header of a PCD file completely before PCL reads it, because PCL's reader trusts
// the header (an empty file or one without a DATA line crashed it; a claim of two billion
// points made it allocate them): every keyword known and in PCL's order, FIELDS/SIZE/TYPE/COUNT
// of equal length with sizes 1, 2, 4 or 8 and types I, U or F, WIDTH x HEIGHT = POINTS at most
// kMaxPcdPoints, and a body that can hold them (binary: every byte; compressed: its own size
// header; ASCII: two characters a point). Returns the declared size. Throws InputError naming
// the file and every problem.
PcdHeaderSize CheckPcdHeader(const std::filesystem::path& path);

}  // namespace semloc::internal
