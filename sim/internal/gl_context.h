#pragma once

#include <memory>

namespace semloc::sim::internal {

// An OSMesa (llvmpipe) OpenGL 3.3+ core-profile context that draws only into framebuffer
// objects. One per renderer; not shareable between threads at the same time.
//
// Before creating the first context it sets LP_NUM_THREADS=2 in the environment unless the
// variable is already set: llvmpipe rasterises with that many threads, and on the 2-core
// machines semloc targets 2 is ~1.5x faster than 1 while more gains nothing (docs/renderer.md).
class GlContext {
 public:
  // Creates the context and makes it current on the calling thread. Throws std::runtime_error
  // if OSMesa cannot create a core-profile context of at least version 3.3.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread (cheap if it already is).
  void MakeCurrent();

  // The entry point of a GL function libOSMesa does not export by name (glClipControl, for
  // one), or nullptr if the implementation lacks it.
  void* GetProcAddress(const char* name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace semloc::sim::internal
