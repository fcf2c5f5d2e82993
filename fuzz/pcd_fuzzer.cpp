// Fuzzes the PCD reader: ReadLaserScanPcd on the input as `scan.pcd`, and a scan it accepts
// must be consistent (LaserScan::Validate()).
// Input: the file's bytes (or fuzz_input.h's multi-file format). Anything but
// semloc::InputError escaping is a bug.
#include <pcl/console/print.h>

#include <cstdlib>
#include <iostream>

#include "core/error.h"
#include "core/pcd_io.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // PCL prints a line for each file it cannot match; the reader's InputError says it already.
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
  static semloc::fuzz::ScratchFolder scratch("pcd", {});
  const auto files = semloc::fuzz::SplitInput(data, size, "scan.pcd");
  if (!files) return -1;
  scratch.Reset(*files);
  try {
    const semloc::LaserScan scan = semloc::ReadLaserScanPcd(scratch.root() / "scan.pcd");
    const std::string problems = scan.Validate();
    if (!problems.empty()) {
      std::cerr << "ReadLaserScanPcd accepted an inconsistent scan: " << problems << "\n";
      std::abort();
    }
  } catch (const semloc::InputError& error) {
    semloc::fuzz::ReportRefusal(error);
  }
  return 0;
}
