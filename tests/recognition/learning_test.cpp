#include "recognition/learning.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/recognition/synthetic_objects.h"

namespace semloc::recognition {
namespace {

ObjectDatabase Learn(const std::vector<TrainingView>& views, LearningOptions options = {}) {
  return LearnObjectDatabase(views, *MakeExtractor(ExtractorKind::kSift), options);
}

const ImageRgb8 kObject = testing::TexturedObject(180, 180, 21);

TEST(Learning, Case3AViewASimilarityExplainsJoinsTheCfcm) {
  const ObjectDatabase db = Learn(
      {testing::ViewOf(kObject, 1, 0), testing::ViewOf(testing::Warped(kObject, 0.9, 8.0), 1, 1)});
  EXPECT_EQ(db.stats.images_before, 2);
  EXPECT_EQ(db.stats.images_after, 1);
  EXPECT_EQ(db.stats.case3, 1);
  ASSERT_EQ(db.cfcms.size(), 1u);
  EXPECT_EQ(db.cfcms[0].views, (std::vector<int>{0, 1}));
  // Only the second view's unmatched parts were added.
  EXPECT_LT(static_cast<int>(db.cfcms[0].parts.size()), db.stats.parts_before);
}

TEST(Learning, Case1AViewWithFewMatchingPairsStartsItsOwnCfcm) {
  const ObjectDatabase db = Learn({testing::ViewOf(kObject, 1, 0),
                                   testing::ViewOf(testing::TexturedObject(180, 180, 99), 1, 1)});
  EXPECT_EQ(db.stats.case1, 2);
  EXPECT_EQ(db.stats.images_after, 2);
}

TEST(Learning, Case2MatchingPairsWithTooLargeASimilarityErrorShareEntriesInANewCfcm) {
  LearningOptions options;
  options.max_mean_error_px = 0.05;  // any real view misses a similarity by more.
  const ObjectDatabase db = Learn(
      {testing::ViewOf(kObject, 1, 0), testing::ViewOf(testing::Warped(kObject, 0.9, 8.0), 1, 1)},
      options);
  EXPECT_EQ(db.stats.case2, 1);
  ASSERT_EQ(db.cfcms.size(), 2u);
  // Without k-means (every entry its own word) the shared entries show as shared words.
  LearningOptions exact = options;
  exact.word_fraction = 1.0;
  const ObjectDatabase all = Learn(
      {testing::ViewOf(kObject, 1, 0), testing::ViewOf(testing::Warped(kObject, 0.9, 8.0), 1, 1)},
      exact);
  EXPECT_LT(all.num_words(),
            static_cast<int>(all.cfcms[0].parts.size() + all.cfcms[1].parts.size()));
}

TEST(Learning, ViewsOfAnotherClassNeverMerge) {
  const ObjectDatabase db = Learn({testing::ViewOf(kObject, 1, 0), testing::ViewOf(kObject, 2, 1)});
  EXPECT_EQ(db.stats.case1, 2);
  EXPECT_EQ(db.cfcms[1].class_id, 2);
}

TEST(Learning, TheLibraryIsTheWordFractionOfTheEntriesAndUnitLength) {
  ObjectDatabase db = Learn({testing::ViewOf(kObject, 1, 0),
                             testing::ViewOf(testing::TexturedObject(180, 180, 99), 1, 1)});
  db.class_names = {"card"};
  EXPECT_EQ(db.stats.parts_after, db.num_words());
  EXPECT_EQ(db.num_words(), static_cast<int>(std::ceil(0.56 * db.stats.parts_before)));
  EXPECT_EQ(db.Validate(), "");
}

TEST(Learning, TheSameViewsAndSeedGiveTheSameDatabase) {
  const std::vector<TrainingView> views = {
      testing::ViewOf(kObject, 1, 0), testing::ViewOf(testing::TexturedObject(150, 120, 4), 1, 1)};
  const ObjectDatabase a = Learn(views);
  const ObjectDatabase b = Learn(views);
  EXPECT_EQ(a.library, b.library);
  ASSERT_EQ(a.cfcms.size(), b.cfcms.size());
  for (size_t c = 0; c < a.cfcms.size(); ++c) {
    ASSERT_EQ(a.cfcms[c].parts.size(), b.cfcms[c].parts.size());
    for (size_t p = 0; p < a.cfcms[c].parts.size(); ++p) {
      EXPECT_EQ(a.cfcms[c].parts[p].word, b.cfcms[c].parts[p].word);
    }
  }
}

TEST(LearningOptions, ReportsEveryViolation) {
  LearningOptions options;
  options.min_pairs = 1;
  options.word_fraction = 0.0;
  const std::string errors = options.Validate();
  EXPECT_THAT(errors, ::testing::HasSubstr("LearningOptions.min_pairs = 1: must be >= 2"));
  EXPECT_THAT(errors, ::testing::HasSubstr("LearningOptions.word_fraction = 0: must be in (0, 1]"));
}

TEST(Learning, RefusesViewsWithoutAFeature) {
  const ImageRgb8 blank(64, 64, 3, 128);
  try {
    Learn({testing::ViewOf(blank, 1, 0)});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no training view yielded a feature (1 views)"));
  }
}

}  // namespace
}  // namespace semloc::recognition
