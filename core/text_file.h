#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace semloc {

// Writes `text` to `path` byte for byte (no newline translation). Throws std::runtime_error
// "cannot write PATH" if the file cannot be written.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

// The largest text file ReadTextFile reads (meta.json, map.json, annotations, TUM and odometry
// text, databases): semloc's own are at most a few megabytes.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{256} << 20;

// The bytes of `path`. Throws InputError naming the file if it cannot be read or is larger than
// kMaxTextFileBytes (checked before reading).
std::string ReadTextFile(const std::filesystem::path& path);

}  // namespace semloc
