#pragma once

// Shared by the tests of scenes/: the test data folder and small helpers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "scenes/scene.h"
#include "tests/support/scene_files.h"

namespace semloc::scenes::test_util {

namespace fs = std::filesystem;

inline constexpr double kMetre = 1e-9;   // positions are copied, not computed: nanometres.
inline constexpr double kAngle = 1e-12;  // radians; degrees -> radians -> degrees costs a few ulps.

inline fs::path DataDir() { return fs::path(SEMLOC_SOURCE_DIR) / "tests" / "scenes" / "data"; }
inline std::string Data(const std::string& name) { return (DataDir() / name).string(); }

// The message LoadScene throws for a scene file, or "" if it loads.
inline std::string LoadErrorOf(const fs::path& path, bool check_meshes = true) {
  return test_support::SceneLoadError(path, check_meshes);
}

// The message LoadScene throws for a data file, or "" if it loads.
inline std::string LoadError(const std::string& name, bool check_meshes = true) {
  return LoadErrorOf(Data(name), check_meshes);
}

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("semloc_scene_test_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes `text` to `name` (which may have folders) under the folder; returns its path.
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace semloc::scenes::test_util
