#pragma once

#include <filesystem>
#include <string>

namespace semloc {

// Writes `text` to `path` byte for byte (no newline translation). Throws std::runtime_error
// "cannot write PATH" if the file cannot be written.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

// The bytes of `path`. Throws InputError naming the file if it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

}  // namespace semloc
