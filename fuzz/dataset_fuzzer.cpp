// Fuzzes the dataset reader: a two-frame semloc-dataset/1 folder (fuzz/data/dataset) with the
// input's files written over it, so one input can replace any file kind (meta.json, map.json,
// groundtruth.txt, odometry.txt, annotations, PNG and TIFF images, PCD scans) or add files.
// DatasetReader opens it and every frame is read, with its odometry.
// Input: fuzz_input.h's multi-file format, all files named. Anything but semloc::InputError
// escaping is a bug.
#include <pcl/console/print.h>

#include "core/dataset.h"
#include "core/error.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // PCL prints a line for each file it cannot match; the reader's InputError says it already.
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
  static semloc::fuzz::ScratchFolder scratch(
      "dataset", {{semloc::fuzz::SourceDir() / "fuzz/data/dataset", ""}});
  const auto files = semloc::fuzz::SplitInput(data, size, "");
  if (!files) return -1;
  scratch.Reset(*files);
  try {
    const semloc::DatasetReader reader(scratch.root());
    for (int i = 0; i < reader.num_frames(); ++i) {
      reader.ReadFrame(i);
      if (i > 0) reader.OdometrySinceFrame(0, i);
    }
  } catch (const semloc::InputError& error) {
    semloc::fuzz::ReportRefusal(error);
  }
  return 0;
}
