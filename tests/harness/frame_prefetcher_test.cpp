// The loop's frame prefetcher: frames in order, every source call on one thread, the source's
// errors passed on at the frame that raised them, and the end of the source reported.
#include "harness/internal/frame_prefetcher.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <thread>

namespace semloc::harness::internal {
namespace {

// Frames 1..count, throwing at `throw_at` (0: never); records the threads it was called on.
class CountingSource : public FrameSource {
 public:
  CountingSource(int count, int throw_at) : count_(count), throw_at_(throw_at) {}
  std::optional<Frame> Next() override {
    threads.insert(std::this_thread::get_id());
    ++calls;
    if (calls == throw_at_) throw std::runtime_error("frame " + std::to_string(calls) + " failed");
    if (calls > count_) return std::nullopt;
    Frame frame;
    frame.index = calls;
    return frame;
  }
  int num_frames() const override { return count_; }
  const PanoramaCamera& camera() const override { return camera_; }
  double camera_height_m() const override { return 1.6; }

  std::set<std::thread::id> threads;
  int calls = 0;

 private:
  int count_, throw_at_;
  PanoramaCamera camera_;
};

TEST(FramePrefetcher, GivesTheFramesInOrderFromOneWorkerThreadThenTheEnd) {
  CountingSource source(5, 0);
  {
    FramePrefetcher prefetcher(source, true);
    for (int k = 1; k <= 5; ++k) {
      const FramePrefetcher::Produced produced = prefetcher.Next();
      ASSERT_TRUE(produced.frame.has_value());
      EXPECT_EQ(produced.frame->index, k);
      EXPECT_GE(produced.produce_ms, 0.0);
    }
    EXPECT_FALSE(prefetcher.Next().frame.has_value());
    EXPECT_FALSE(prefetcher.Next().frame.has_value());  // and stays ended.
  }
  EXPECT_EQ(source.threads.size(), 1u);
  EXPECT_EQ(source.threads.count(std::this_thread::get_id()), 0u);
}

TEST(FramePrefetcher, PassesOnTheSourcesErrorAtTheFrameThatRaisedIt) {
  CountingSource source(5, 3);
  FramePrefetcher prefetcher(source, true);
  EXPECT_EQ(prefetcher.Next().frame->index, 1);
  EXPECT_EQ(prefetcher.Next().frame->index, 2);
  try {
    prefetcher.Next();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "frame 3 failed");
  }
}

TEST(FramePrefetcher, DisabledCallsTheSourceOnTheCallersThread) {
  CountingSource source(2, 0);
  FramePrefetcher prefetcher(source, false);
  EXPECT_EQ(prefetcher.Next().frame->index, 1);
  EXPECT_EQ(source.threads.size(), 1u);
  EXPECT_EQ(source.threads.count(std::this_thread::get_id()), 1u);
}

TEST(FramePrefetcher, StopsCleanlyWithAFrameStillInFlight) {
  CountingSource source(100, 0);
  { FramePrefetcher prefetcher(source, true); }  // destroyed before any Next.
  EXPECT_LE(source.calls, 1);
}

}  // namespace
}  // namespace semloc::harness::internal
