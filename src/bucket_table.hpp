#pragma once
#include <omp.h>

#include <cstddef>
#include <vector>

namespace curvesmooth {

/// Entries listed by bucket in one flat table (compressed rows): bucket b's entries are entries[first[b] ..
/// first[b + 1]).
template <class Entry>
struct BucketTable {
  std::vector<int> first;  // buckets + 1 offsets
  std::vector<Entry> entries;
};

/// The table of the items' entries, each bucket's in item order, and within an item in the order it gives them:
/// for_each_entry(item, add) calls add(bucket, entry) for each entry of the item. It is called twice per item (a
/// counting pass, then the fill) and must give the same buckets both times. O(items + buckets + entries); the
/// table depends on nothing but what for_each_entry gives, so the grids and orders built on it do not either.
/// On a team (outside a parallel region, many items, and a count array per thread small beside the items) each
/// thread counts and fills a contiguous range of items, its entries in a bucket after those of the ranges before
/// it: the serial table, entry for entry. for_each_entry must then be safe to call from several threads at once.
/// \pre 0 <= bucket < buckets, and the entries number at most INT_MAX.
template <class Entry, class ForEachEntry>
BucketTable<Entry> bucket_table(int buckets, int items, const ForEachEntry& for_each_entry) {
  BucketTable<Entry> table;
  table.first.assign(static_cast<std::size_t>(buckets) + 1, 0);
  const long team = omp_in_parallel() ? 1 : omp_get_max_threads();
  if (team == 1 || items < (1 << 16) || team * buckets > 4L * items) {
    for (int item = 0; item < items; ++item)
      for_each_entry(item, [&](int bucket, const Entry&) { ++table.first[bucket + 1]; });
    for (int bucket = 0; bucket < buckets; ++bucket) table.first[bucket + 1] += table.first[bucket];
    table.entries.resize(static_cast<std::size_t>(table.first[buckets]));
    std::vector<int> next(table.first.begin(), table.first.end() - 1);
    for (int item = 0; item < items; ++item)
      for_each_entry(item, [&](int bucket, const Entry& entry) { table.entries[next[bucket]++] = entry; });
    return table;
  }
  // Per thread and bucket: its range's count, then where its next entry goes within the bucket. Made here, on the
  // calling thread, as is the table (its heap then holds them).
  std::vector<int> slot(static_cast<std::size_t>(team) * buckets, 0);
#pragma omp parallel num_threads(team)
  {
    const long thread = omp_get_thread_num(), threads = omp_get_num_threads();
    const int begin = static_cast<int>(items * thread / threads), end = static_cast<int>(items * (thread + 1) / threads);
    int* const mine = slot.data() + thread * buckets;
    for (int item = begin; item < end; ++item)
      for_each_entry(item, [&](int bucket, const Entry&) { ++mine[bucket]; });
#pragma omp barrier
#pragma omp for schedule(static)
    for (int bucket = 0; bucket < buckets; ++bucket) {
      int before = 0;
      for (long t = 0; t < threads; ++t) {
        int& count = slot[t * buckets + bucket];
        const int own = count;
        count = before;
        before += own;
      }
      table.first[bucket + 1] = before;
    }
#pragma omp master
    {
      for (int bucket = 0; bucket < buckets; ++bucket) table.first[bucket + 1] += table.first[bucket];
      table.entries.resize(static_cast<std::size_t>(table.first[buckets]));
    }
#pragma omp barrier
    for (int item = begin; item < end; ++item)
      for_each_entry(item, [&](int bucket, const Entry& entry) {
        table.entries[table.first[bucket] + mine[bucket]++] = entry;
      });
  }
  return table;
}

}  // namespace curvesmooth
