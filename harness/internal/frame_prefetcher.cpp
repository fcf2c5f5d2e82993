#include "harness/internal/frame_prefetcher.h"

#include <chrono>

namespace semloc::harness::internal {
namespace {

using Clock = std::chrono::steady_clock;

FramePrefetcher::Produced Produce(FrameSource& source) {
  const Clock::time_point start = Clock::now();
  FramePrefetcher::Produced produced;
  produced.frame = source.Next();
  produced.produce_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return produced;
}

}  // namespace

FramePrefetcher::FramePrefetcher(FrameSource& source, bool enabled)
    : source_(source), enabled_(enabled) {
  if (enabled_) worker_ = std::thread([this] { Work(); });
}

FramePrefetcher::~FramePrefetcher() {
  if (!enabled_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void FramePrefetcher::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stop_ || (want_next_ && !ended_); });
    if (stop_) return;
    want_next_ = false;
    lock.unlock();
    std::optional<Produced> produced;
    std::exception_ptr error;
    try {
      produced = Produce(source_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error) {
      error_ = error;
      ended_ = true;
    } else {
      ended_ = !produced->frame.has_value();
      slot_ = std::move(produced);
    }
    changed_.notify_all();
  }
}

FramePrefetcher::Produced FramePrefetcher::Next() {
  if (!enabled_) return Produce(source_);
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return slot_.has_value() || ended_; });
  if (!slot_) {
    if (error_) std::rethrow_exception(error_);
    return {};  // the source ended before.
  }
  Produced produced = std::move(*slot_);
  slot_.reset();
  want_next_ = true;  // make the one after while the caller works on this one.
  lock.unlock();
  changed_.notify_all();
  return produced;
}

}  // namespace semloc::harness::internal
