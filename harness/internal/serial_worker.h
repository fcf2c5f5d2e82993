#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace semloc::harness::internal {

// One long-lived thread that runs one task at a time, for work that overlaps the caller's (a
// frame written while the next renders). A thread per task, as std::async makes, left about
// 1.5 KB resident behind per task in libraries' per-thread state: 15 MB over 10,000 frames.
class SerialWorker {
 public:
  SerialWorker();
  ~SerialWorker();  // waits for the task in flight, then joins.
  SerialWorker(const SerialWorker&) = delete;
  SerialWorker& operator=(const SerialWorker&) = delete;

  // Starts `task` on the worker after waiting for the previous one (Wait). Rethrows what the
  // previous task threw.
  void Run(std::function<void()> task);
  // Waits until no task is in flight; rethrows what it threw.
  void Wait();

 private:
  void Work();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> task_;  // set while a task waits or runs.
  bool busy_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace semloc::harness::internal
