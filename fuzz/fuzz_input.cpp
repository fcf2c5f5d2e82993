#include "fuzz/fuzz_input.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>

namespace semloc::fuzz {
namespace {

bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-' || c == '/';
}

bool IsValidName(std::string_view name) {
  if (name.empty() || name.size() > 100 || name.front() == '/') return false;
  for (char c : name) {
    if (!IsNameChar(c)) return false;
  }
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find('/', start);
    if (end == std::string_view::npos) end = name.size();
    const std::string_view part = name.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

}  // namespace

std::optional<std::vector<InputFile>> SplitInput(const std::uint8_t* data, std::size_t size,
                                                 std::string_view first_name) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<InputFile> files;
  std::set<std::string, std::less<>> names;
  std::size_t marker = text.find(kFileMarker);
  const std::string_view head = text.substr(0, marker);
  if (!first_name.empty() && (!head.empty() || marker == std::string_view::npos)) {
    files.push_back({std::string(first_name), head});
    names.insert(std::string(first_name));
  }
  while (marker != std::string_view::npos) {
    const std::size_t name_start = marker + kFileMarker.size();
    const std::size_t name_end = text.find('\n', name_start);
    if (name_end == std::string_view::npos) return std::nullopt;
    const std::string_view name = text.substr(name_start, name_end - name_start);
    if (!IsValidName(name) || !names.insert(std::string(name)).second) return std::nullopt;
    marker = text.find(kFileMarker, name_end);
    const std::size_t body_end = marker == std::string_view::npos ? text.size() : marker;
    files.push_back({std::string(name), text.substr(name_end + 1, body_end - name_end - 1)});
  }
  return files;
}

std::string JoinInput(const std::vector<std::pair<std::string, std::string>>& files) {
  std::string out;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (i > 0) {
      out += kFileMarker;
      out += files[i].first;
      out += '\n';
    }
    out += files[i].second;
  }
  return out;
}

ScratchFolder::ScratchFolder(std::string_view target, const std::vector<Source>& sources) {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path temp = tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";
  base_ = temp / ("semloc-fuzz-" + std::string(target) + "-" + std::to_string(::getpid()));
  template_ = base_ / "template";
  input_ = base_ / "input";
  std::filesystem::remove_all(base_);
  std::filesystem::create_directories(template_);
  std::filesystem::create_directories(input_);
  for (const Source& source : sources) {
    const std::filesystem::path to = template_ / source.to;
    std::filesystem::create_directories(
        std::filesystem::is_directory(source.from) ? to : to.parent_path());
    std::filesystem::copy(source.from, to, std::filesystem::copy_options::recursive);
  }
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(base_, ignored);
}

void ScratchFolder::Reset(const std::vector<InputFile>& files) {
  // libFuzzer's timers interrupt system calls, and std::filesystem gives up on EINTR rather
  // than retrying: start over then.
  for (int attempt = 0;; ++attempt) {
    std::error_code error;
    std::filesystem::remove_all(input_, error);
    if (!error) {
      std::filesystem::copy(template_, input_, std::filesystem::copy_options::recursive, error);
    }
    if (!error) break;
    if (error != std::errc::interrupted || attempt == 100) {
      throw std::filesystem::filesystem_error("cannot reset the scratch folder", template_, input_,
                                              error);
    }
  }
  for (const InputFile& file : files) {
    const std::filesystem::path path = input_ / file.name;
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
    // A name that runs through a file the template or an earlier name made (a/b over a) is
    // left out: the reader then finds what is there.
    if (error) continue;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(file.bytes.data(), static_cast<std::streamsize>(file.bytes.size()));
  }
}

void ReportRefusal(const std::exception& error) {
  static const bool verbose = std::getenv("SEMLOC_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::cerr << "refused: " << error.what() << "\n";
}

std::filesystem::path SourceDir() { return SEMLOC_SOURCE_DIR; }

std::vector<ScratchFolder::Source> ShippedSceneFiles(const std::filesystem::path& to) {
  std::vector<ScratchFolder::Source> files;
  for (const auto& entry : std::filesystem::directory_iterator(SourceDir() / "scenes")) {
    if (entry.is_regular_file()) files.push_back({entry.path(), to / entry.path().filename()});
  }
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.from < b.from; });
  return files;
}

}  // namespace semloc::fuzz
