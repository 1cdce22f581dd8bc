#pragma once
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
/// \pre 0 <= bucket < buckets, and the entries number at most INT_MAX.
template <class Entry, class ForEachEntry>
BucketTable<Entry> bucket_table(int buckets, int items, const ForEachEntry& for_each_entry) {
  BucketTable<Entry> table;
  table.first.assign(static_cast<std::size_t>(buckets) + 1, 0);
  for (int item = 0; item < items; ++item)
    for_each_entry(item, [&](int bucket, const Entry&) { ++table.first[bucket + 1]; });
  for (int bucket = 0; bucket < buckets; ++bucket) table.first[bucket + 1] += table.first[bucket];
  table.entries.resize(static_cast<std::size_t>(table.first[buckets]));
  std::vector<int> next(table.first.begin(), table.first.end() - 1);
  for (int item = 0; item < items; ++item)
    for_each_entry(item, [&](int bucket, const Entry& entry) { table.entries[next[bucket]++] = entry; });
  return table;
}

}  // namespace curvesmooth
