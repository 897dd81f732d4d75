#pragma once
// The force kernels' two passes over the blocks of first particles (pair_list.hpp), run as
// one pipeline instead of two loops with a barrier between them: each thread takes the next
// block's pairs, and finishes each block it took as soon as every block up to it has its
// pairs done (its particles' crossing shares come from blocks ≤ it only). A block is thus
// finished soon after its pairs, by the same thread, while its particles are still in that
// core's cache. Which thread runs what, and when, decides no bit: every pass does the same
// sums whenever it runs.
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
  }

  // Called by every thread of the region (or by one thread alone): pairs(b, slot) once for
  // every block and, once pairs(k) returned for all k ≤ b, finish(b, slot) by the thread that
  // did pairs(b), with the same slot (0 .. kSlots−1): a thread's slots hold the blocks it has
  // done the pairs of and not finished, so a block's partial sums can wait for their finish in
  // a small buffer of that thread's, in cache, instead of in arrays over all particles.
  template <class Pairs, class Finish>
  void run(Pairs&& pairs, Finish&& finish) {
    int pending[kSlots];  // blocks done but not finished, oldest first, in slots head, head+1, ...
    int head = 0, count = 0;
    int ready = 0;  // this thread has seen blocks [0, ready) with their pairs done
    for (;;) {
      if (count > 0) {
        const int c = pending[head];
        while (ready <= c && done_[ready].load(std::memory_order_acquire)) ++ready;
        if (ready > c) {
          finish(c, head);
          head = (head + 1) % kSlots;
          --count;
          continue;
        }
      }
      if (count < kSlots && next_pairs_.load(std::memory_order_relaxed) < n_) {
        const int b = next_pairs_.fetch_add(1, std::memory_order_relaxed);
        if (b < n_) {
          const int slot = (head + count) % kSlots;
          pairs(b, slot);
          done_[b].store(true, std::memory_order_release);
          pending[slot] = b;
          ++count;
          continue;
        }
      }
      if (count == 0) return;  // nothing of this thread's left to finish, no pairs left to take
      // Its oldest block waits for an earlier block's pairs, which another thread is doing.
      pause();
    }
  }

  static constexpr int kSlots = 4;

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  int n_ = 0, capacity_ = 0;
  std::unique_ptr<std::atomic<bool>[]> done_;
  std::atomic<int> next_pairs_{0};
};

}  // namespace tpms::dem
