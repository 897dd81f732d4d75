#pragma once
// The force kernels' two passes over the blocks of first particles (pair_list.hpp), run as
// one pipeline instead of two loops with a barrier between them: each thread takes the next
// block's pairs, and finishes each block it took as soon as that block's feeders (the earlier
// blocks with pairs into it, whose crossing shares it adds) have their pairs done. A block is
// thus finished soon after its pairs, by the same thread, while its particles are still in
// that core's cache. Where the storage has two sides (spatial_order.hpp), the blocks make
// two ranges, and each thread takes blocks of its own range (threads 0, 2, … the first,
// 1, 3, … the second) before it helps with the other's: at every step a thread works on the
// same half of the bed, so the data it writes stays in its core's cache and only the
// separator's crosses to the other core. Which thread runs what, and when, decides no bit:
// every pass does the same sums whenever it runs.
//
// No thread can wait for ever: a range's blocks are taken in increasing order, a block's
// feeders are earlier blocks, the first range's are in it, and a thread waits only on its
// oldest block, whose feeders are taken (so done soon) or lie in the first range, which
// whatever thread works there takes without waiting on anything untaken.
#include <omp.h>

#include <atomic>
#include <memory>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tpms::dem {

class BlockPipeline {
 public:
  // Serial, before the parallel region: n_blocks blocks, none begun; the second range begins
  // at block second_range (0: one range); block b's feeders are feeders[feeder_start[b] ..
  // feeder_start[b+1]) (kept by the caller for the pass).
  void reset(int n_blocks, int second_range, const int* feeder_start, const int* feeders) {
    if (n_blocks > capacity_) {
      done_ = std::make_unique<std::atomic<bool>[]>(n_blocks);
      capacity_ = n_blocks;
    }
    for (int b = 0; b < n_blocks; ++b) done_[b].store(false, std::memory_order_relaxed);
    ranges_ = second_range > 0 && second_range < n_blocks ? 2 : 1;
    range_end_[0] = ranges_ == 2 ? second_range : n_blocks;
    range_end_[1] = n_blocks;
    next_[0].store(0, std::memory_order_relaxed);
    next_[1].store(range_end_[0], std::memory_order_relaxed);
    feeder_start_ = feeder_start;
    feeders_ = feeders;
  }

  // Called by every thread of the region (or by one thread alone): pairs(b, slot) once for
  // every block and, once pairs(k) returned for b and its feeders k, finish(b, slot) by the
  // thread that did pairs(b), with the same slot (0 .. kSlots−1): a thread's slots hold the
  // blocks it has done the pairs of and not finished, so a block's partial sums can wait for
  // their finish in a small buffer of that thread's, in cache, instead of in arrays over all
  // particles.
  template <class Pairs, class Finish>
  void run(Pairs&& pairs, Finish&& finish) {
    const int home = omp_get_thread_num() % ranges_;
    int pending[kSlots];  // blocks done but not finished, oldest first, in slots head, head+1, ...
    int head = 0, count = 0;
    int checked = 0;  // the oldest block's feeders [0, checked) have their pairs done
    for (;;) {
      if (count > 0) {
        const int c = pending[head];
        const int first = feeder_start_[c], n_feeders = feeder_start_[c + 1] - first;
        while (checked < n_feeders && done_[feeders_[first + checked]].load(std::memory_order_acquire)) ++checked;
        if (checked == n_feeders) {
          finish(c, head);
          head = (head + 1) % kSlots;
          --count;
          checked = 0;
          continue;
        }
      }
      if (count < kSlots) {
        const int b = take(home);
        if (b >= 0) {
          const int slot = (head + count) % kSlots;
          pairs(b, slot);
          done_[b].store(true, std::memory_order_release);
          pending[slot] = b;
          ++count;
          continue;
        }
      }
      if (count == 0) return;  // nothing of this thread's left to finish, no pairs left to take
      // Its oldest block waits for a feeder's pairs, which another thread is doing.
      pause();
    }
  }

  static constexpr int kSlots = 4;

 private:
  // The next untaken block of range home, else of the other range; −1: none left.
  int take(int home) {
    for (int k = 0; k < ranges_; ++k) {
      const int r = (home + k) % ranges_;
      if (next_[r].load(std::memory_order_relaxed) >= range_end_[r]) continue;
      const int b = next_[r].fetch_add(1, std::memory_order_relaxed);
      if (b < range_end_[r]) return b;
    }
    return -1;
  }

  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  int capacity_ = 0, ranges_ = 1;
  int range_end_[2] = {0, 0};
  std::unique_ptr<std::atomic<bool>[]> done_;
  std::atomic<int> next_[2];
  const int* feeder_start_ = nullptr;
  const int* feeders_ = nullptr;
};

}  // namespace tpms::dem
