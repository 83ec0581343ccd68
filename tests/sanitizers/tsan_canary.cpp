// TSan canary for ./scripts/test --sanitize thread (docs/reliability.md): shows that the
// TSan build against the instrumented oneTBB (scripts/tsan-deps) both sees a
// real race inside a tbb::parallel_for body and does not report TBB's task
// hand-over as one. Without the first, a clean TSan run of the suite would
// mean nothing; without the second, every parallel test would fail.
//
//   tsan_canary racy    two chunks of one parallel_for, on two threads at the
//                       same time, increment one plain int: TSan must report
//                       a data race (scripts/test expects its report).
//   tsan_canary clean   the same two chunks each write their own slot, and the
//                       caller reads both after parallel_for returned (ordered
//                       only by TBB's join): must run without a report.
//
// Exit codes: 0 done, 2 bad argument, 3 the two chunks did not run on two
// threads within 10 s (inconclusive: fewer than two TBB threads).
// Built and run by scripts/test alone (not a CTest test: it needs the TSan
// runtime and the instrumented libtbb); no inertigrasp code involved.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string_view>
#include <thread>

namespace {

// Each chunk waits until both have started, so that they certainly run on two
// threads at once. Relaxed atomics: they order nothing (TSan agrees), so they
// cannot hide the race.
bool wait_for_both(std::atomic<int>& arrived) {
  arrived.fetch_add(1, std::memory_order_relaxed);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (arrived.load(std::memory_order_relaxed) < 2) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::yield();
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view mode = argc == 2 ? argv[1] : "";
  if (mode != "racy" && mode != "clean") {
    std::fprintf(stderr, "usage: tsan_canary racy|clean\n");
    return 2;
  }
  std::atomic<int> arrived{0};
  std::atomic<bool> both{true};
  int shared = 0;                // racy: both chunks write it
  std::array<int, 2> slots{};    // clean: one slot per chunk
  tbb::task_arena arena(2);
  arena.execute([&] {
    // simple_partitioner with grain 1: exactly two chunks, [0,1) and [1,2).
    tbb::parallel_for(
        tbb::blocked_range<int>(0, 2, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int i = r.begin(); i != r.end(); ++i) {
            if (mode == "racy") {
              ++shared;
            } else {
              slots[static_cast<std::size_t>(i)] = i + 1;
            }
            if (!wait_for_both(arrived)) both.store(false, std::memory_order_relaxed);
          }
        },
        tbb::simple_partitioner());
  });
  if (!both.load()) {
    std::fprintf(stderr, "tsan_canary: the two chunks did not run on two threads at once\n");
    return 3;
  }
  const int result = mode == "racy" ? shared : slots[0] + slots[1];
  std::printf("tsan_canary %s: %d\n", argv[1], result);
  return 0;
}
