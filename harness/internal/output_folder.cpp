#include "harness/internal/output_folder.h"

#include <fcntl.h>     // AT_FDCWD.
#include <signal.h>    // kill.
#include <stdio.h>     // renameat2, RENAME_NOREPLACE, RENAME_EXCHANGE (glibc, _GNU_SOURCE).
#include <sys/file.h>  // flock.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace semloc::harness::internal {

namespace fs = std::filesystem;

namespace {

// errno of renameat2(from, to, flags), 0 on success.
int Rename(const fs::path& from, const fs::path& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0 ? 0 : errno;
}

[[noreturn]] void ThrowTaken(const std::string& shown) {
  throw std::runtime_error("--out " + shown +
                           ": another writer completed its output there while this one ran; "
                           "it was left as it is and this run's output discarded");
}

[[noreturn]] void ThrowFailed(const std::string& shown, int error) {
  throw std::runtime_error("--out " + shown +
                           ": cannot move the finished output into place: " + std::strerror(error));
}

// Removes the `<dir>.partial-<pid>` folders of writers that are gone (killed, so their
// destructors never ran); those of live processes are other writers' work in progress.
void RemoveStalePartials(const fs::path& dir) {
  const std::string prefix = dir.filename().string() + ".partial-";
  std::vector<fs::path> stale;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    if (::kill(static_cast<pid_t>(std::stol(digits)), 0) != 0 && errno == ESRCH) {
      stale.push_back(entry.path());
    }
  }
  for (const fs::path& path : stale) fs::remove_all(path, ec);
}

}  // namespace

PartialFolder::PartialFolder(const fs::path& dir)
    : path_(dir.parent_path() /
            (dir.filename().string() + ".partial-" + std::to_string(::getpid()))) {
  RemoveStalePartials(dir);
  std::error_code ec;
  fs::remove_all(path_, ec);
  fs::create_directories(path_, ec);
  if (ec || !fs::is_directory(path_)) {
    throw std::runtime_error("cannot create " + path_.string() + ": " + ec.message());
  }
}

PartialFolder::~PartialFolder() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void PartialFolder::Publish(const fs::path& dir, bool replace, const std::string& shown) {
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  const bool empty = exists && fs::is_directory(dir, ec) && fs::is_empty(dir, ec);
  if (!exists || empty) {
    // NOREPLACE keeps a folder another writer created in the meantime; over an empty folder a
    // plain rename fails with ENOTEMPTY or EEXIST once another writer has filled it.
    int error = Rename(path_, dir, exists ? 0u : RENAME_NOREPLACE);
    if (error == EINVAL && !exists) {
      // A file system without renameat2's flags: check and rename, a narrow race instead.
      error = fs::exists(dir, ec) ? EEXIST : Rename(path_, dir, 0u);
    }
    if (error == EEXIST || error == ENOTEMPTY) ThrowTaken(shown);
    if (error != 0) ThrowFailed(shown, error);
    published_ = true;
    return;
  }
  if (!replace) ThrowTaken(shown);
  int error = Rename(path_, dir, RENAME_EXCHANGE);
  if (error == EINVAL) {
    // Without RENAME_EXCHANGE: the old folder aside, the new one in, the old one removed; a
    // writer killed between the two renames leaves the old folder under <dir>.old-<pid>.
    const fs::path old =
        dir.parent_path() / (dir.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old, ec);
    error = Rename(dir, old, 0u);
    if (error == 0) error = Rename(path_, dir, 0u);
    if (error != 0) ThrowFailed(shown, error);
    published_ = true;
    fs::remove_all(old, ec);
    return;
  }
  if (error != 0) ThrowFailed(shown, error);
  published_ = true;
  fs::remove_all(path_, ec);  // now the old folder's contents.
}

void PartialFolder::MergeInto(const fs::path& dir, const std::string& last,
                              const std::string& shown) {
  const int lock = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock < 0) ThrowFailed(shown, errno);
  if (::flock(lock, LOCK_EX) != 0) {
    const int error = errno;
    ::close(lock);
    ThrowFailed(shown, error);
  }
  std::error_code ec;
  fs::remove(dir / last, ec);
  // Replaces dir/name by path_/name; the old entry ends up in path_ and is removed with it.
  auto move_in = [&](const std::string& name) {
    const fs::path from = path_ / name, to = dir / name;
    int error = fs::exists(fs::symlink_status(to, ec)) ? Rename(from, to, RENAME_EXCHANGE)
                                                       : Rename(from, to, 0u);
    if (error == EINVAL) {
      fs::remove_all(to, ec);
      error = Rename(from, to, 0u);
    }
    if (error != 0) {
      ::close(lock);
      ThrowFailed(shown, error);
    }
  };
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(path_, ec)) {
    if (entry.path().filename() != last) names.push_back(entry.path().filename().string());
  }
  for (const std::string& name : names) move_in(name);
  if (fs::exists(path_ / last, ec)) move_in(last);
  ::close(lock);
  published_ = true;
  fs::remove_all(path_, ec);  // the replaced entries.
}

}  // namespace semloc::harness::internal
