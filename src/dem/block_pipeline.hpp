#pragma once
// The force kernels' two passes over the blocks of first particles (pair_list.hpp), run as
// one pipeline instead of two loops with a barrier between them: each thread takes the next
// block's pairs, or, as soon as every block up to c has its pairs done, finishes block c
// (its particles' crossing shares come from blocks ≤ c only). A thread that ends its last
// pair block early thus finishes blocks instead of waiting, and a block is finished soon
// after its pairs, while its particles are still in cache. Which thread runs what, and
// when, decides no bit: every pass does the same sums whenever it runs.
#include <atomic>
#include <memory>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tpms::dem {

class BlockPipeline {
 public:
  // Serial, before the parallel region: n_blocks blocks, none begun.
  void reset(int n_blocks) {
    if (n_blocks > capacity_) {
      done_ = std::make_unique<std::atomic<bool>[]>(n_blocks);
      capacity_ = n_blocks;
    }
    for (int b = 0; b < n_blocks; ++b) done_[b].store(false, std::memory_order_relaxed);
    n_ = n_blocks;
    next_pairs_.store(0, std::memory_order_relaxed);
    next_finish_.store(0, std::memory_order_relaxed);
  }

  // Called by every thread of the region (or by one thread alone): pairs(b) once for every
  // block, then finish(c) once for every block c, after pairs(k) returned for all k ≤ c.
  template <class Pairs, class Finish>
  void run(Pairs&& pairs, Finish&& finish) {
    int ready = 0;  // this thread has seen blocks [0, ready) with their pairs done
    for (;;) {
      int c = next_finish_.load(std::memory_order_relaxed);
      if (c >= n_) return;
      while (ready <= c && done_[ready].load(std::memory_order_acquire)) ++ready;
      if (ready > c) {
        if (next_finish_.compare_exchange_weak(c, c + 1, std::memory_order_relaxed)) finish(c);
        continue;
      }
      if (next_pairs_.load(std::memory_order_relaxed) < n_) {
        const int b = next_pairs_.fetch_add(1, std::memory_order_relaxed);
        if (b < n_) {
          pairs(b);
          done_[b].store(true, std::memory_order_release);
        }
        continue;
      }
      pause();  // only finishing is left, and block c's pairs run on another thread
    }
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  int n_ = 0, capacity_ = 0;
  std::unique_ptr<std::atomic<bool>[]> done_;
  std::atomic<int> next_pairs_{0}, next_finish_{0};
};

}  // namespace tpms::dem
