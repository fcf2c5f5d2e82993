#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace semloc::fuzz {

// One file of a fuzz input: a relative path in the scratch folder and its bytes.
struct InputFile {
  std::string name;
  std::string_view bytes;
};

// The line that starts a new file in a fuzz input: "\n@@file NAME\n".
inline constexpr std::string_view kFileMarker = "\n@@file ";

// Splits a fuzz input into files. The bytes before the first marker are the file `first_name`
// (left out when `first_name` is empty or there are none); each "\n@@file NAME\n" starts the
// file NAME. A name is 1 to 100 characters of [A-Za-z0-9._-/], relative, without empty, "." or
// ".." components, so an input writes only inside its scratch folder. Returns nullopt, so the
// input is skipped, for a bad or repeated name.
std::optional<std::vector<InputFile>> SplitInput(const std::uint8_t* data, std::size_t size,
                                                 std::string_view first_name);

// The inverse of SplitInput for seed corpora: `files` joined with markers, the first one
// without (it takes the target's first name).
std::string JoinInput(const std::vector<std::pair<std::string, std::string>>& files);

// A folder the target reads its input from, rebuilt for every input: a copy of a template
// with the input's files written over it. Lives under $TMPDIR (or /tmp) and is removed with
// the object.
class ScratchFolder {
 public:
  // A file or folder the template is made of, copied to `to` (relative to the input folder;
  // a folder's contents recursively).
  struct Source {
    std::filesystem::path from;
    std::filesystem::path to;
  };
  // `target` names the folder. Throws std::filesystem::filesystem_error if it cannot be made.
  ScratchFolder(std::string_view target, const std::vector<Source>& sources);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  // Empties the input folder, copies the template in and writes `files` (making their folders).
  void Reset(const std::vector<InputFile>& files);
  // The input folder.
  const std::filesystem::path& root() const { return input_; }

 private:
  std::filesystem::path base_;
  std::filesystem::path template_;
  std::filesystem::path input_;
};

// Prints a refused input's message when SEMLOC_FUZZ_VERBOSE is set (to see what a corpus
// reaches); otherwise nothing, so the fuzzer runs quietly.
void ReportRefusal(const std::exception& error);

// The shipped data the targets start from (the source tree, compiled in).
std::filesystem::path SourceDir();

// The shipped scene files (scenes/*.yaml and their data files, not the assets folder, so a
// copy per input stays small), to be copied into the folder `to`.
std::vector<ScratchFolder::Source> ShippedSceneFiles(const std::filesystem::path& to);

}  // namespace semloc::fuzz
