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
/// On a team (outside a parallel region, many items, and the threads' count arrays together at most twice the
/// items) each thread counts and fills a contiguous chunk of items, its entries in a bucket after those of the
/// chunks before it: the serial table, entry for entry. for_each_entry must then be safe to call from several
/// threads at once, and must not throw.
/// \pre 0 <= bucket < buckets, and the entries number at most INT_MAX.
template <class Entry, class ForEachEntry>
BucketTable<Entry> bucket_table(int buckets, int items, const ForEachEntry& for_each_entry) {
  BucketTable<Entry> table;
  table.first.assign(static_cast<std::size_t>(buckets) + 1, 0);
  const long team = omp_in_parallel() ? 1 : omp_get_max_threads();
  // Small tables (a label crop's) go without any region: three inactive ones made a 1000-item table 1.1 -> 4.9 us.
  if (team == 1 || items < (1 << 16) || team * buckets > 2L * items) {
    for (int item = 0; item < items; ++item)
      for_each_entry(item, [&](int bucket, const Entry&) { ++table.first[bucket + 1]; });
    for (int bucket = 0; bucket < buckets; ++bucket) table.first[bucket + 1] += table.first[bucket];
    table.entries.resize(static_cast<std::size_t>(table.first[buckets]));
    std::vector<int> next(table.first.begin(), table.first.end() - 1);
    for (int item = 0; item < items; ++item)
      for_each_entry(item, [&](int bucket, const Entry& entry) { table.entries[next[bucket]++] = entry; });
    return table;
  }
  // The items in contiguous chunks, one a thread: per chunk and bucket its count, then where its next entry goes
  // within the bucket. The arrays are made between the regions, on the calling thread (its heap then holds them, and
  // an allocation's failure is an exception, which may not leave a region).
  const int chunks = static_cast<int>(team);
  const auto chunk_begin = [&](int chunk) { return static_cast<int>(static_cast<long>(items) * chunk / chunks); };
  std::vector<int> slot(static_cast<std::size_t>(chunks) * buckets, 0);
#pragma omp parallel for schedule(static)
  for (int chunk = 0; chunk < chunks; ++chunk) {
    int* const mine = slot.data() + static_cast<std::size_t>(chunk) * buckets;
    for (int item = chunk_begin(chunk), end = chunk_begin(chunk + 1); item < end; ++item)
      for_each_entry(item, [&](int bucket, const Entry&) { ++mine[bucket]; });
  }
#pragma omp parallel for schedule(static)
  for (int bucket = 0; bucket < buckets; ++bucket) {
    int before = 0;
    for (int chunk = 0; chunk < chunks; ++chunk) {
      int& count = slot[static_cast<std::size_t>(chunk) * buckets + bucket];
      const int own = count;
      count = before;
      before += own;
    }
    table.first[bucket + 1] = before;
  }
  for (int bucket = 0; bucket < buckets; ++bucket) table.first[bucket + 1] += table.first[bucket];
  table.entries.resize(static_cast<std::size_t>(table.first[buckets]));
#pragma omp parallel for schedule(static)
  for (int chunk = 0; chunk < chunks; ++chunk) {
    int* const mine = slot.data() + static_cast<std::size_t>(chunk) * buckets;
    for (int item = chunk_begin(chunk), end = chunk_begin(chunk + 1); item < end; ++item)
      for_each_entry(item, [&](int bucket, const Entry& entry) {
        table.entries[table.first[bucket] + mine[bucket]++] = entry;
      });
  }
  return table;
}

}  // namespace curvesmooth
