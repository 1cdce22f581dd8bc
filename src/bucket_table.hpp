#pragma once
#include <vector>

namespace curvesmooth {

/// Entries of items listed by bucket in one flat table (compressed rows): bucket b's entries are
/// entries[first[b] .. first[b + 1]), in item order, and within an item in the order it gives them. for_each_entry(
/// item, add) calls add(bucket, entry) for each entry of the item; it is called twice per item (a counting pass,
/// then the fill), and must give the same buckets both times. O(items + buckets + entries), and a function of the
/// items alone: the grids, slabs and orders built on it do not depend on anything else.
template <class Entry, class ForEachEntry>
void bucket_table(int buckets, int items, const ForEachEntry& for_each_entry, std::vector<int>& first,
                  std::vector<Entry>& entries) {
  first.assign(static_cast<std::size_t>(buckets) + 1, 0);
  for (int item = 0; item < items; ++item) for_each_entry(item, [&](int bucket, const Entry&) { ++first[bucket + 1]; });
  for (int bucket = 0; bucket < buckets; ++bucket) first[bucket + 1] += first[bucket];
  entries.resize(static_cast<std::size_t>(first[buckets]));
  std::vector<int> next(first.begin(), first.end() - 1);
  for (int item = 0; item < items; ++item)
    for_each_entry(item, [&](int bucket, const Entry& entry) { entries[next[bucket]++] = entry; });
}

}  // namespace curvesmooth
