// How N ranks divide a volume.
#include <gtest/gtest.h>

#include "core/error.h"
#include "parallel/partition.h"

namespace volren {
namespace {

TEST(RankGrid, TheLongestAxisGetsTheLargestFactor) {
  EXPECT_EQ(rank_grid({128, 128, 256}, 1), (Index3{1, 1, 1}));
  EXPECT_EQ(rank_grid({128, 128, 256}, 2), (Index3{1, 1, 2}));
  for (int n : {4, 8, 16}) {
    const Index3 g = rank_grid({128, 128, 256}, n);
    EXPECT_EQ(g[0] * g[1] * g[2], n);
    EXPECT_GE(g[2], g[0]) << n;
    EXPECT_GE(g[2], g[1]) << n;
  }
  EXPECT_EQ(rank_grid({256, 64, 64}, 3), (Index3{3, 1, 1}));
  EXPECT_EQ(rank_grid({64, 300, 64}, 5), (Index3{1, 5, 1}));
}

TEST(RankGrid, TooManyRanksIsAClearError) {
  try {
    rank_grid({4, 4, 4}, 27);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "ranks");
    EXPECT_NE(std::string(e.what()).find("at most 8 ranks fit"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rank_grid({1, 1, 1}, 2), InputError);
  EXPECT_NO_THROW(rank_grid({4, 4, 4}, 8));
  EXPECT_THROW(rank_grid({64, 64, 64}, 7 * 37), InputError) << "a prime beyond every axis";
}

}  // namespace
}  // namespace volren
