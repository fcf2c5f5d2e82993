#include "multimodal/image_detector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "core/error.h"

namespace semloc::multimodal {
namespace {

// A noisy background with, optionally, the "object": a dark ring of radius r around (cx, cy).
ImageRgb8 Scene(int width, int height, double cx, double cy, double r, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 12.0);
  std::uniform_real_distribution<double> tone(90.0, 200.0);
  const double background = tone(rng);
  ImageRgb8 image(width, height, 3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double value = background + noise(rng);
      if (r > 0.0) {
        const double d = std::hypot(u + 0.5 - cx, v + 0.5 - cy);
        if (std::abs(d - r) < 0.25 * r) value = 30.0 + noise(rng);
      }
      for (int c = 0; c < 3; ++c)
        image.at(u, v, c) = static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0));
    }
  }
  return image;
}

struct Trained {
  ImageDetector detector;
  std::vector<ImageRgb8> held_positives, held_negatives, positives;
};

Trained Train() {
  std::mt19937_64 rng(11);
  std::vector<ImageRgb8> positives, negatives, held_positives, held_negatives;
  for (int i = 0; i < 80; ++i) {
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    (i < 60 ? positives : held_positives)
        .push_back(Scene(40, 40, 20 + jitter(rng), 20 + jitter(rng), 11 + jitter(rng), rng));
  }
  // Windows of 32 px with 4 px of context on every side. Negatives: background, and rings off
  // the window's centre by 6-20 px (as windows cut at
  // random from views would be), or too small or too large.
  std::uniform_real_distribution<double> offset(6.0, 20.0), sign(-1.0, 1.0);
  for (int i = 0; i < 400; ++i) {
    ImageRgb8 negative;
    if (i % 3 == 0) {
      negative = Scene(40, 40, 0, 0, 0, rng);
    } else if (i % 3 == 1) {
      const double dx = offset(rng) * (sign(rng) < 0 ? -1 : 1);
      const double dy = offset(rng) * (sign(rng) < 0 ? -1 : 1) * (i % 2);
      negative = Scene(40, 40, 20 + dx, 20 + dy, 11, rng);
    } else {
      negative = Scene(40, 40, 20, 20, i % 2 == 0 ? 6 : 20, rng);
    }
    (i < 300 ? negatives : held_negatives).push_back(negative);
  }
  ImageDetectorOptions options;
  options.patches_per_positive = 3;
  options.first_stage_negatives = 150;
  options.first_stage_rounds = 20;
  options.boost.rounds = 30;
  ImageDetector detector = ImageDetector::Train(positives, negatives, options, rng);
  return {std::move(detector), held_positives, held_negatives, positives};
}

TEST(ImageDetector, SeparatesHeldOutWindowsAndTrimsItsDictionary) {
  const Trained t = Train();
  int right = 0, total = 0;
  for (const ImageRgb8& w : t.held_positives) right += t.detector.LogOdds(w) > 0, ++total;
  for (const ImageRgb8& w : t.held_negatives) right += t.detector.LogOdds(w) < 0, ++total;
  EXPECT_GT(static_cast<double>(right) / total, 0.95);
  // Stage 2 keeps only the patches stage 1 used.
  EXPECT_LT(t.detector.dictionary().patches.size(), 180u);
  EXPECT_GT(t.detector.dictionary().patches.size(), 0u);
}

TEST(ImageDetector, FindsTheObjectInALargerImageAtTwoScales) {
  const Trained t = Train();
  std::mt19937_64 rng(5);
  for (const double radius : {11.0, 14.0}) {  // 14 px: 1.25 x the training size.
    const ImageRgb8 image = Scene(120, 90, 70, 40, radius, rng);
    std::vector<Detection> found = NonMaximumSuppression(t.detector.Detect(image, 0.0), 0.3);
    ASSERT_FALSE(found.empty()) << radius;
    const double half = radius * 16.0 / 11.0;
    const PixelBox truth{static_cast<int>(70 - half), static_cast<int>(40 - half),
                         static_cast<int>(70 + half) - 1, static_cast<int>(40 + half) - 1};
    EXPECT_GT(Overlap(found[0].box, truth), 0.5) << radius;
  }
}

TEST(ImageDetector, SavedAndLoadedGivesTheSameLogOdds) {
  const Trained t = Train();
  const std::string path =
      (std::filesystem::temp_directory_path() / "semloc_image_detector_test.yml.gz").string();
  t.detector.Save(path);
  const ImageDetector loaded = ImageDetector::Load(path);
  ASSERT_EQ(loaded.dictionary().patches.size(), t.detector.dictionary().patches.size());
  double worst = 0.0;
  for (const ImageRgb8& w : t.held_positives) {
    worst = std::max(worst, std::abs(loaded.LogOdds(w) - t.detector.LogOdds(w)));
  }
  EXPECT_LT(worst, 1e-6);
  std::filesystem::remove(path);
}

TEST(ImageDetector, LoadRefusesAFileThatIsNotADetector) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "semloc_not_a_detector.yml";
  std::ofstream(path) << "%YAML:1.0\nformat: something-else\n";
  EXPECT_THAT([&] { ImageDetector::Load(path.string()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "format = something-else: expected semloc-image-detector/1")));
  std::filesystem::remove(path);
  EXPECT_THAT([&] { ImageDetector::Load(path.string()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(path.string())));
}

TEST(ImageDetector, DetectManyGivesEachDetectorsOwnDetections) {
  const Trained t = Train();
  std::mt19937_64 rng(9);
  const ImageRgb8 image = Scene(120, 90, 50, 45, 12.0, rng);
  const std::vector<std::vector<Detection>> many =
      ImageDetector::DetectMany({&t.detector, &t.detector}, image, -2.0);
  const std::vector<Detection> one = t.detector.Detect(image, -2.0);
  ASSERT_EQ(many.size(), 2u);
  ASSERT_EQ(many[1].size(), one.size());
  ASSERT_FALSE(one.empty());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(many[1][i].score, one[i].score);
    EXPECT_EQ(many[1][i].box.u0, one[i].box.u0);
    EXPECT_EQ(many[1][i].box.v1, one[i].box.v1);
  }
}

// The search drops windows early and computes responses only where windows still in play read
// them; what it returns must be every window at or above the threshold, scored as the dense
// responses score it, bit for bit. Compared on the full-resolution level, whose boxes are the
// only ones of exactly the window's size.
TEST(ImageDetector, DetectReturnsEveryWindowAboveTheThresholdWithItsDenseScore) {
  const Trained t = Train();
  std::mt19937_64 rng(21);
  const ImageRgb8 image = Scene(200, 150, 130, 60, 11.0, rng);
  const PatchDictionary& dictionary = t.detector.dictionary();
  const std::vector<ImageF32> responses = PatchResponses(MakePatchChannels(image), dictionary);
  const int stride = ImageDetectorOptions().stride_px;
  std::vector<float> features(responses.size());
  for (const double threshold : {-4.0, 0.0, 4.0}) {
    std::vector<Detection> expected;
    int windows = 0;
    for (int y = 0; y < responses[0].height; y += stride) {
      for (int x = 0; x < responses[0].width; x += stride) {
        for (size_t f = 0; f < responses.size(); ++f) features[f] = responses[f].at(x, y);
        const double score = t.detector.classifier().LogOdds(features.data());
        ++windows;
        if (score < threshold) continue;
        Detection d;
        d.box = {x, y, x + dictionary.window_width - 1, y + dictionary.window_height - 1};
        d.score = score;
        expected.push_back(d);
      }
    }
    std::vector<Detection> found;
    for (const Detection& d : t.detector.Detect(image, threshold)) {
      if (d.box.u1 - d.box.u0 + 1 == dictionary.window_width &&
          d.box.v1 - d.box.v0 + 1 == dictionary.window_height) {
        found.push_back(d);
      }
    }
    ASSERT_EQ(found.size(), expected.size()) << threshold;
    // Few windows pass, so the search had most of them to drop.
    EXPECT_LT(found.size(), windows / 4u) << threshold;
    for (size_t i = 0; i < found.size(); ++i) {
      EXPECT_EQ(found[i].box.u0, expected[i].box.u0) << threshold << " " << i;
      EXPECT_EQ(found[i].box.v0, expected[i].box.v0) << threshold << " " << i;
      EXPECT_EQ(found[i].score, expected[i].score) << threshold << " " << i;
    }
  }
}

// What the cascade drops on views, and what that costs, is measured in docs/multimodal.md.
TEST(ImageDetector, CascadeReturnsSomeOfTheExactDetectionsWithTheirScoresAndFindsTheObject) {
  const Trained t = Train();
  std::mt19937_64 rng(23);
  // The ring, and around it rings too small and too large: the negatives' kinds.
  ImageRgb8 image = Scene(200, 120, 60, 60, 11.0, rng);
  for (const auto& [cx, r] : {std::pair{120.0, 6.0}, std::pair{160.0, 20.0}}) {
    const ImageRgb8 other = Scene(200, 120, cx, 60, r, rng);
    for (int v = 0; v < 120; ++v) {
      for (int u = static_cast<int>(cx - 25); u < std::min(200, static_cast<int>(cx + 25)); ++u) {
        for (int c = 0; c < 3; ++c) image.at(u, v, c) = other.at(u, v, c);
      }
    }
  }
  const std::vector<Detection> exact = t.detector.Detect(image, kRejectionMinLogOdds);
  const std::vector<Detection> cascade =
      t.detector.Detect(image, kRejectionMinLogOdds, DetectSearch::kCascade);
  ASSERT_FALSE(cascade.empty());
  EXPECT_LE(cascade.size(), exact.size());
  int unmatched = 0;
  for (const Detection& c : cascade) {
    unmatched += std::none_of(exact.begin(), exact.end(), [&](const Detection& e) {
      return e.box.u0 == c.box.u0 && e.box.v0 == c.box.v0 && e.box.u1 == c.box.u1 &&
             e.box.v1 == c.box.v1 && e.score == c.score;
    });
  }
  EXPECT_EQ(unmatched, 0);
  const std::vector<Detection> best = NonMaximumSuppression(cascade, 0.3);
  const PixelBox truth{44, 44, 75, 75};
  EXPECT_GT(Overlap(best[0].box, truth), 0.5);
  // A slack keeps more, never fewer; a negative one is refused.
  EXPECT_GE(t.detector.Detect(image, kRejectionMinLogOdds, DetectSearch::kCascade, 8.0).size(),
            cascade.size());
  EXPECT_THAT([&] { t.detector.Detect(image, 0.0, DetectSearch::kCascade, -1.0); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("cascade_slack = -1")));
}

// The trace is, after each tree, the least partial sum of the training positives the whole
// classifier keeps.
TEST(ImageDetector, TheRejectionTraceIsTheLeastSumOfTheKeptTrainingPositives) {
  const Trained t = Train();
  const std::vector<double>& trace = t.detector.rejection_trace();
  const BoostedClassifier& classifier = t.detector.classifier();
  ASSERT_EQ(static_cast<int>(trace.size()), classifier.num_trees());
  std::vector<double> least(trace.size(), std::numeric_limits<double>::infinity());
  int kept = 0;
  for (const ImageRgb8& w : t.positives) {
    const std::vector<ImageF32> responses =
        PatchResponses(MakePatchChannels(w), t.detector.dictionary());
    std::vector<float> features;
    for (const ImageF32& r : responses) features.push_back(r.at(4, 4));
    if (classifier.LogOdds(features.data()) < kRejectionMinLogOdds) continue;
    ++kept;
    double sum = 0.0;
    for (int k = 0; k < classifier.num_trees(); ++k) {
      sum += classifier.TreeResponse(k, features.data());
      least[k] = std::min(least[k], sum);
    }
  }
  EXPECT_GT(kept, 50);
  EXPECT_EQ(least, trace);
}

TEST(ImageDetector, PartialSumsEndAtHalfTheLogOddsAndSetTheTraceTheyAreTakenFrom) {
  Trained t = Train();
  std::vector<std::vector<double>> sums;
  for (const ImageRgb8& w : t.held_positives) {
    sums.push_back(t.detector.PartialSums(w));
    EXPECT_EQ(2.0 * sums.back().back(), t.detector.LogOdds(w));
  }
  const std::vector<double> least = LeastPartialSums(sums);
  ASSERT_EQ(least.size(), sums[0].size());
  for (size_t k = 0; k < least.size(); ++k) {
    double expected = sums[0][k];
    for (const std::vector<double>& s : sums) expected = std::min(expected, s[k]);
    EXPECT_EQ(least[k], expected);
  }
  t.detector.SetRejectionTrace(least);
  EXPECT_EQ(t.detector.rejection_trace(), least);
  EXPECT_TRUE(LeastPartialSums({}).empty());
  EXPECT_THAT(
      [&] {
        LeastPartialSums({{1.0, 2.0}, {1.0}});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("expected one length")));
  EXPECT_THAT([&] { t.detector.SetRejectionTrace({1.0}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("1 values; expected one number per tree (30)")));
}

TEST(ImageDetector, SavedAndLoadedKeepsTheRejectionTraceAndOlderFilesRefuseTheCascade) {
  const Trained t = Train();
  // Per process: ctest runs tests side by side.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("semloc_image_detector_trace_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "detector.yml").string();
  t.detector.Save(path);
  const ImageDetector loaded = ImageDetector::Load(path);
  EXPECT_EQ(loaded.rejection_trace(), t.detector.rejection_trace());
  // The same file without the trace (the last key), as files written before it.
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("rejection_trace");
  ASSERT_NE(at, std::string::npos);
  const std::string older = (dir / "older.yml").string();
  std::ofstream(older) << text.substr(0, at);
  const ImageDetector old = ImageDetector::Load(older);
  EXPECT_TRUE(old.rejection_trace().empty());
  std::mt19937_64 rng(3);
  const ImageRgb8 image = Scene(60, 60, 30, 30, 11.0, rng);
  EXPECT_EQ(old.Detect(image, 0.0).size(), t.detector.Detect(image, 0.0).size());
  EXPECT_THAT([&] { old.Detect(image, 0.0, DetectSearch::kCascade); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("the cascade search needs the detector's rejection trace")));
  std::filesystem::remove_all(dir);
}

TEST(ImageDetector, RefusesWindowsOfMixedSizes) {
  std::mt19937_64 rng(1);
  const std::vector<ImageRgb8> positives = {ImageRgb8(40, 40, 3), ImageRgb8(38, 40, 3)};
  EXPECT_THAT([&] { ImageDetector::Train(positives, {ImageRgb8(40, 40, 3)}, {}, rng); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("positives[1] is 38x40x3; expected 40x40 RGB")));
  const std::vector<ImageRgb8> tiny = {ImageRgb8(10, 10, 3)};
  EXPECT_THAT([&] { ImageDetector::Train(tiny, tiny, {}, rng); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("leave 2x2 inside their 4 px context")));
  EXPECT_THAT([&] { ImageDetector::Train(positives, {}, {}, rng); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("0 negatives")));
}

}  // namespace
}  // namespace semloc::multimodal
