#pragma once
// Items grouped by a bucket number in compressed rows (a stable counting sort): cells of a
// grid and the particles in them, pairs by particle, histories by owner. The items of bucket b
// are items[start[b] .. start[b+1]), in increasing item order; an item whose key is negative
// belongs to no bucket.
#include <cstddef>
#include <vector>

namespace tpms {

struct Buckets {
  std::vector<int> start;  // n_buckets + 1 entries
  std::vector<int> items;
};

// key(i) for i in [0, n_items): the bucket of item i (< n_buckets), or negative for none.
template <class Key>
Buckets bucket_by(std::size_t n_buckets, std::size_t n_items, Key&& key) {
  Buckets b;
  b.start.assign(n_buckets + 1, 0);
  for (std::size_t i = 0; i < n_items; ++i)
    if (const int k = key(i); k >= 0) ++b.start[k + 1];
  for (std::size_t k = 0; k < n_buckets; ++k) b.start[k + 1] += b.start[k];
  b.items.resize(b.start[n_buckets]);
  std::vector<int> fill(b.start.begin(), b.start.end() - 1);
  for (std::size_t i = 0; i < n_items; ++i)
    if (const int k = key(i); k >= 0) b.items[fill[k]++] = static_cast<int>(i);
  return b;
}

// For items already in bucket order (key(i) non-decreasing): the row starts alone.
template <class Key>
std::vector<int> row_starts(std::size_t n_buckets, std::size_t n_items, Key&& key) {
  std::vector<int> start(n_buckets + 1, 0);
  for (std::size_t i = 0; i < n_items; ++i) ++start[key(i) + 1];
  for (std::size_t k = 0; k < n_buckets; ++k) start[k + 1] += start[k];
  return start;
}

}  // namespace tpms
