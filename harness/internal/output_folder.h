#pragma once

// Writing a results folder so that it appears whole or not at all: the files go into a
// temporary sibling, which replaces the target in one rename at the end.

#include <filesystem>
#include <string>

namespace semloc::harness::internal {

// A temporary sibling `<dir>.partial-<pid>` of the output folder, removed on destruction unless
// Publish() moved it into place. A killed writer leaves it behind under that name, never at
// `dir`; the next writer to the same `dir` removes those whose process is gone.
class PartialFolder {
 public:
  // Creates the folder (empty). Throws std::runtime_error naming it if it cannot be created.
  explicit PartialFolder(const std::filesystem::path& dir);
  ~PartialFolder();
  PartialFolder(const PartialFolder&) = delete;
  PartialFolder& operator=(const PartialFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Moves the folder to `dir` atomically (Linux renameat2):
  // - `dir` missing: renamed there unless another writer created it meanwhile;
  // - `dir` an empty folder: renamed over it unless another writer filled it meanwhile;
  // - `dir` not empty: only with `replace`, exchanged with it in one step and the old contents
  //   removed afterwards, so `dir` always holds either the old or the new folder whole.
  // Throws std::runtime_error naming `shown` when another writer got there first (nothing of
  // its is changed) or a rename fails.
  void Publish(const std::filesystem::path& dir, bool replace, const std::string& shown);

  // Moves each entry of the folder into the existing folder `dir`, which may hold other files
  // that are left alone: an entry of the same name is replaced in one step (exchanged, then
  // the old one removed). `last` (a file name) is removed from `dir` first and moved in last,
  // so a writer killed on the way leaves `dir` without it: it marks the output complete.
  // Writers merging into one folder take turns (an advisory lock on `dir`). Throws
  // std::runtime_error naming `shown` if a move fails.
  void MergeInto(const std::filesystem::path& dir, const std::string& last,
                 const std::string& shown);

 private:
  std::filesystem::path path_;
  bool published_ = false;
};

}  // namespace semloc::harness::internal
