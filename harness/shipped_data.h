#pragma once

#include <filesystem>

namespace semloc::harness {

// The folder holding the shipped `scenes/` and `suites/`: $SEMLOC_DATA_DIR when set; else an
// installed tree's <prefix>/share/semloc, found from where the code running this was installed
// (the binary, libsemloc or the Python module); else the source tree it was built from. Throws
// InputError naming all three when none of them holds scenes/station.yaml.
std::filesystem::path ShippedDataDir();

// ShippedDataDir() / "scenes" / "station.yaml".
std::filesystem::path ShippedStation();

}  // namespace semloc::harness
