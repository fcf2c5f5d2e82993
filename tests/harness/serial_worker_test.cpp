#include "harness/internal/serial_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace semloc::harness::internal {
namespace {

TEST(SerialWorker, RunsTasksOneAfterAnotherInOrder) {
  std::vector<int> order;
  std::atomic<int> running{0};
  bool overlapped = false;
  {
    SerialWorker worker;
    for (int i = 0; i < 50; ++i) {
      worker.Run([&, i] {
        if (running.fetch_add(1) != 0) overlapped = true;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        order.push_back(i);
        running.fetch_sub(1);
      });
    }
    worker.Wait();
  }
  EXPECT_FALSE(overlapped);
  ASSERT_EQ(order.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
}

TEST(SerialWorker, RethrowsATasksErrorOnTheNextWait) {
  SerialWorker worker;
  worker.Run([] { throw std::runtime_error("disk full"); });
  try {
    worker.Wait();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
  bool ran = false;
  worker.Run([&] { ran = true; });  // the error was taken; the worker goes on.
  worker.Wait();
  EXPECT_TRUE(ran);
}

TEST(SerialWorker, DestructionWaitsForTheTaskInFlight) {
  std::atomic<bool> finished{false};
  {
    SerialWorker worker;
    worker.Run([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      finished = true;
    });
  }
  EXPECT_TRUE(finished);
}

}  // namespace
}  // namespace semloc::harness::internal
