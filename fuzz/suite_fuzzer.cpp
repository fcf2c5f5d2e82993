// Fuzzes the suite parser: LoadSuite on `suites/suite.yaml` (scenes resolve against the
// scratch folder's copies of the shipped scene files, as `../scenes/station.yaml` does in the
// shipped suites), then ExpandSuite, whose runs must all be numbered in order.
// Input: fuzz_input.h's multi-file format. Anything but semloc::InputError escaping is a bug.
#include <cstdlib>
#include <iostream>

#include "core/error.h"
#include "fuzz/fuzz_input.h"
#include "stress/suite.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static semloc::fuzz::ScratchFolder scratch("suite", semloc::fuzz::ShippedSceneFiles("scenes"));
  const auto files = semloc::fuzz::SplitInput(data, size, "suites/suite.yaml");
  if (!files) return -1;
  scratch.Reset(*files);
  try {
    const semloc::stress::Suite suite =
        semloc::stress::LoadSuite(scratch.root() / "suites/suite.yaml");
    const std::vector<semloc::stress::RunSpec> runs = semloc::stress::ExpandSuite(suite);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].index != static_cast<int>(i)) {
        std::cerr << "ExpandSuite numbered run " << i << " as " << runs[i].index << "\n";
        std::abort();
      }
    }
  } catch (const semloc::InputError& error) {
    semloc::fuzz::ReportRefusal(error);
  }
  return 0;
}
