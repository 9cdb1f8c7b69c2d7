// Shards: I/N parsed with I from 0, and the shards of a grid cover every point once.
#include "sweep/shard.h"

#include <gtest/gtest.h>

#include <vector>

#include "sweep/sweep_error.h"

namespace sliderlab::sweep {
namespace {

TEST(Shard, ParsesZeroBasedIOfN) {
  const Shard shard = parse_shard("3/4");
  EXPECT_EQ(shard.index, 3u);
  EXPECT_EQ(shard.count, 4u);
  EXPECT_EQ(shard.text(), "3/4");
  for (const std::string text : {"4/4", "1/0", "-1/4", "a/4", "1/", "/4", "1", "1/4x", ""})
    EXPECT_THROW(parse_shard(text), SweepInputError) << text;
}

TEST(Shard, TheShardsOfAGridCoverEveryPointExactlyOnce) {
  for (const size_t total : {0u, 1u, 7u, 10u, 1600u})
    for (const size_t count : {1u, 3u, 4u, 11u}) {
      std::vector<int> seen(total, 0);
      for (size_t i = 0; i < count; ++i) {
        const Shard shard{i, count};
        for (size_t r = 0; r < shard.row_count(total); ++r) {
          const size_t point = shard.point_of_row(r);
          ASSERT_LT(point, total);
          EXPECT_EQ(point % count, i);
          ++seen[point];
        }
      }
      for (size_t p = 0; p < total; ++p) EXPECT_EQ(seen[p], 1) << p << " of " << total;
    }
}

}  // namespace
}  // namespace sliderlab::sweep
