#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/frame.h"

namespace semloc::harness::internal {

// Runs a FrameSource one frame ahead on a worker thread, so frame k + 1 renders (and degrades)
// while the caller detects and localizes frame k. Every call to the source happens on the
// worker, in order, so a live simulation's OpenGL context stays on one thread; the frames are
// the source's own, so the results match a serial loop bit for bit. Disabled, Next calls the
// source on the caller's thread.
class FramePrefetcher {
 public:
  FramePrefetcher(FrameSource& source, bool enabled);
  ~FramePrefetcher();  // stops and joins the worker (a frame in flight is finished first).
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  struct Produced {
    std::optional<Frame> frame;  // nullopt after the last.
    double produce_ms = 0.0;     // the source's own time for it (wall, on the worker).
  };
  // The next frame. Rethrows what the source threw for it.
  Produced Next();

 private:
  void Work();

  FrameSource& source_;
  bool enabled_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Produced> slot_;  // the frame made ahead, waiting for Next.
  std::exception_ptr error_;
  bool want_next_ = true;  // the worker should make a frame.
  bool stop_ = false;
  bool ended_ = false;  // the source gave nullopt or threw: nothing more to make.
  std::thread worker_;
};

}  // namespace semloc::harness::internal
