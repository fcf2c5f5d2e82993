#include "core/random.h"

#include <gtest/gtest.h>

namespace semloc {
namespace {

// The values are pinned: datasets written by earlier versions are reproduced only if the
// derivation never changes.
TEST(SplitMix64, MatchesTheReferenceSequence) {
  // First output of the reference generator seeded with 0 (Vigna's splitmix64.c).
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafull);
}

TEST(DeriveSeed, IsPinnedForFramesAndNamedStreams) {
  EXPECT_EQ(DeriveSeed(5, streams::kFrame, 3), 0xce61248c734f5c4full);
  EXPECT_EQ(DeriveSeed(1, streams::kSettling), 0x21c0e5bd7a71d960ull);
  EXPECT_EQ(DeriveSeed(7, std::uint64_t{2} << 32, 4), 0xd208a25cb0782412ull);
}

TEST(DeriveSeed, DiffersPerIndexStreamAndSeed) {
  EXPECT_NE(DeriveSeed(5, streams::kFrame, 3), DeriveSeed(5, streams::kFrame, 4));
  EXPECT_NE(DeriveSeed(5, streams::kFrame, 3), DeriveSeed(6, streams::kFrame, 3));
  EXPECT_NE(DeriveSeed(5, streams::kSettling, 0), DeriveSeed(5, streams::kOdometry, 0));
  EXPECT_NE(DeriveSeed(5, streams::kFrame, 0), DeriveSeed(5, streams::kOdometry, 0));
}

}  // namespace
}  // namespace semloc
