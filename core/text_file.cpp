#include "core/text_file.h"

#include <cerrno>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/error.h"

namespace semloc {

void WriteTextFile(const std::filesystem::path& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(CannotWrite(path.string(), errno));
}

std::string ReadTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxTextFileBytes) {
    throw InputError(Problem{
        .file = path.string(),
        .value = std::to_string(bytes) + " bytes",
        .expected = "at most " + std::to_string(kMaxTextFileBytes >> 20) + " MiB for a text file"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Problem{.file = path.string(), .expected = "file not found"});
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace semloc
