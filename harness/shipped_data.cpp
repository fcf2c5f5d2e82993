#include "harness/shipped_data.h"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#include "core/error.h"

namespace semloc::harness {

namespace fs = std::filesystem;

namespace {

bool HoldsScenes(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "scenes" / "station.yaml", ec);
}

// The file (executable or shared object) this function's code was loaded from.
fs::path LoadedFrom() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&LoadedFrom), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  const fs::path path = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : path;
}

// <prefix>/share/semloc for the first ancestor of `file` that has one: bin/semloc,
// lib/libsemloc.so and lib/python3/dist-packages/semloc/_semloc.so all lie below a prefix.
fs::path InstalledDataDir(const fs::path& file) {
  fs::path dir = file.parent_path();
  for (int up = 0; up < 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (HoldsScenes(dir / "share" / "semloc")) return dir / "share" / "semloc";
    if (dir == dir.root_path()) break;
  }
  return {};
}

}  // namespace

fs::path ShippedDataDir() {
  if (const char* env = std::getenv("SEMLOC_DATA_DIR"); env != nullptr && *env != '\0') {
    if (HoldsScenes(env)) return env;
    throw InputError(Problem{.key = "SEMLOC_DATA_DIR",
                             .value = env,
                             .expected = "expected a folder with scenes/station.yaml (an "
                                         "installed share/semloc or a source tree)"});
  }
  const fs::path loaded = LoadedFrom();
  if (fs::path installed = InstalledDataDir(loaded); !installed.empty()) return installed;
  const fs::path source = SEMLOC_SOURCE_DIR;
  if (HoldsScenes(source)) return source;
  throw InputError(
      Problem{.key = "shipped scenes",
              .value = "not found",
              .expected = "expected scenes/station.yaml under $SEMLOC_DATA_DIR (unset), under a "
                          "share/semloc beside " +
                          loaded.string() + " or in the source tree " + source.string()});
}

fs::path ShippedStation() { return ShippedDataDir() / "scenes" / "station.yaml"; }

}  // namespace semloc::harness
