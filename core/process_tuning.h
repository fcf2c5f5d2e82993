#pragma once

namespace semloc {

// Tunes glibc's allocator for semloc's per-frame work: blocks up to 32 MiB (a doubled panorama's
// scale-space level is 19 MB) come from the heap instead of their own mmap, and freed memory is
// kept (up to 1 GiB at the heap's top) rather than returned to the kernel. Otherwise every frame
// maps fresh pages and pays a page fault for each: on the 2-core development VM that was two
// thirds of seed 001's recognition time (1.30 s against 0.46 s per panorama,
// docs/recognition.md). Process-wide, so only programs call it (the semloc command line, the
// benchmarks), never a library. A no-op without glibc. Returns whether the settings took.
bool KeepFreedMemoryForReuse();

}  // namespace semloc
