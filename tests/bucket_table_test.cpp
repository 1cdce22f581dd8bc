#include "bucket_table.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <random>
#include <vector>

using curvesmooth::bucket_table;

TEST_CASE("bucket_table lists every entry in its bucket, in item order, as lists per bucket would", "[bucket_table]") {
  // 500 items, each with 0 to 3 entries in random buckets of 40 (some repeated, some buckets left empty).
  std::mt19937 random(5);
  std::uniform_int_distribution<int> bucket_of(0, 39), entries_of(0, 3);
  std::vector<std::vector<std::pair<int, long>>> item_entries(500);
  for (int item = 0; item < 500; ++item)
    for (int k = entries_of(random); k > 0; --k) item_entries[item].push_back({bucket_of(random), 1000L * item + k});
  std::vector<std::vector<long>> expected(40);
  for (const auto& entries : item_entries)
    for (const auto& [bucket, entry] : entries) expected[bucket].push_back(entry);

  const auto table = bucket_table<long>(40, 500, [&](int item, auto&& add) {
    for (const auto& [bucket, entry] : item_entries[item]) add(bucket, entry);
  });
  const std::vector<int>& first = table.first;
  REQUIRE(first.size() == 41);
  CHECK(first.front() == 0);
  CHECK(first.back() == static_cast<int>(table.entries.size()));
  for (int bucket = 0; bucket < 40; ++bucket) {
    INFO("bucket " << bucket);
    CHECK(std::vector<long>(table.entries.begin() + first[bucket], table.entries.begin() + first[bucket + 1]) ==
          expected[bucket]);
  }
}

TEST_CASE("bucket_table of no items is a table of empty buckets", "[bucket_table]") {
  const auto table = bucket_table<int>(3, 0, [](int, auto&&) {});
  CHECK(table.first == std::vector<int>{0, 0, 0, 0});
  CHECK(table.entries.empty());
  const auto none = bucket_table<int>(0, 0, [](int, auto&&) {});
  CHECK(none.first == std::vector<int>{0});
}

TEST_CASE("bucket_table on a team is the serial table, entry for entry, on any number of threads", "[bucket_table]") {
  // 200 000 items (above the team's threshold), 0 to 3 entries each in 5 000 buckets, most of them in a few.
  std::mt19937 random(7);
  std::uniform_int_distribution<int> bucket_of(0, 4999), crowded(0, 9), entries_of(0, 3);
  std::vector<std::vector<std::pair<int, int>>> item_entries(200000);
  for (int item = 0; item < 200000; ++item)
    for (int k = entries_of(random); k > 0; --k)
      item_entries[item].push_back({k == 1 ? crowded(random) : bucket_of(random), 4 * item + k});
  const auto table_on = [&](int threads) {
    const int team = omp_get_max_threads();
    omp_set_num_threads(threads);
    const auto table = bucket_table<int>(5000, 200000, [&](int item, auto&& add) {
      for (const auto& [bucket, entry] : item_entries[item]) add(bucket, entry);
    });
    omp_set_num_threads(team);
    return table;
  };
  const auto serial = table_on(1);
  std::vector<std::vector<int>> expected(5000);
  for (const auto& entries : item_entries)
    for (const auto& [bucket, entry] : entries) expected[bucket].push_back(entry);
  for (int bucket = 0; bucket < 5000; ++bucket)
    REQUIRE(std::vector<int>(serial.entries.begin() + serial.first[bucket],
                             serial.entries.begin() + serial.first[bucket + 1]) == expected[bucket]);
  for (const int threads : {2, 3}) {
    INFO(threads << " threads");
    const auto team = table_on(threads);
    CHECK(team.first == serial.first);
    CHECK(team.entries == serial.entries);
  }
}
