#include "detection/soft_detector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/angles.h"
#include "core/error.h"
#include "detection/reference/random_images.h"
#include "detection/reference/reference_detector.h"
#include "detection/templates.h"

namespace semloc::detection {
namespace {

using ::testing::HasSubstr;

PanoramaCamera SoftDetectorCamera() {
  PanoramaCamera camera;
  camera.width = 256;
  camera.height = 64;
  return camera;
}

ImageRgb8 Crop(const ImageRgb8& image, int u0, int v0, int w, int h) {
  ImageRgb8 out(w, h, 3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      for (int c = 0; c < 3; ++c) out.at(u, v, c) = image.at((u0 + u) % image.width, v0 + v, c);
  return out;
}

// Copies `patch` into `image` with its left column at u0 (wrapping) and top row at v0.
void Paste(const ImageRgb8& patch, int u0, int v0, ImageRgb8& image) {
  for (int v = 0; v < patch.height; ++v)
    for (int u = 0; u < patch.width; ++u)
      for (int c = 0; c < 3; ++c) image.at((u0 + u) % image.width, v0 + v, c) = patch.at(u, v, c);
}

void ExpectAgreement(const SoftDetection& fast, const std::vector<reference::ClassResult>& slow) {
  ASSERT_EQ(fast.classes.size(), slow.size());
  for (size_t k = 0; k < slow.size(); ++k) {
    const ClassHeatmaps& f = fast.classes[k];
    ASSERT_EQ(f.heatmap.width, slow[k].width_blocks);
    ASSERT_EQ(f.heatmap.height, slow[k].height_blocks);
    double worst = 0.0;
    for (size_t i = 0; i < slow[k].heatmap.size(); ++i) {
      worst = std::max(worst, std::abs(f.heatmap.data[i] - slow[k].heatmap[i]));
    }
    EXPECT_LE(worst, 1e-4) << "class " << k << " 2D heatmap";
    ASSERT_EQ(f.bearing.values.size(), slow[k].bearing.size());
    for (size_t i = 0; i < slow[k].bearing.size(); ++i) {
      ASSERT_NEAR(f.bearing.values[i], slow[k].bearing[i], 1e-4) << "class " << k << " bin " << i;
    }
  }
}

TEST(SoftDetector, AgreesWithTheReferenceOnRandomImagesAtEveryScaleWithFlips) {
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 5, 21);
  std::vector<SoftTemplate> templates = {
      {"a", 1, reference::RandomImage(24, 16, 4, 22)},
      {"b", 2, reference::RandomImage(22, 13, 3, 23)},  // cropped to 20 x 12 (whole blocks).
      {"c", 3, Crop(panorama, 100, 20, 28, 20)},        // a true match in the panorama.
  };
  for (const std::vector<double>& scales :
       {std::vector<double>{1.0}, std::vector<double>{0.75}, std::vector<double>{0.5},
        std::vector<double>{1.0, 0.75, 0.5}, std::vector<double>{1.3, 0.6}}) {
    SoftDetectorOptions options;
    options.scales = scales;
    options.num_bins = 90;
    const SoftDetector detector(options, templates, camera);
    SCOPED_TRACE("scales[0] = " + std::to_string(scales[0]));
    ExpectAgreement(detector.Detect(panorama),
                    reference::Detect(panorama, camera, templates, options));
  }
}

// An elliptical object mask of `width` x `height` (1 channel, 255 inside), as `semloc
// templates` stores a rendered instance's silhouette.
ImageRgb8 EllipseMask(int width, int height) {
  ImageRgb8 mask(width, height, 1);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double x = (u + 0.5) / width * 2.0 - 1.0, y = (v + 0.5) / height * 2.0 - 1.0;
      mask.at(u, v) = x * x + y * y <= 1.0 ? 255 : 0;
    }
  }
  return mask;
}

// The configuration detect-eval and semloc run use: masked templates (only blocks mostly on the
// object take part, b_T counts them) and a per-template elevation band.
TEST(SoftDetector, AgreesWithTheReferenceForMaskedTemplatesAndTemplateBands) {
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 5, 41);
  std::vector<SoftTemplate> templates = {
      {"a", 1, reference::RandomImage(24, 20, 4, 42), EllipseMask(24, 20)},
      {"b", 2, Crop(panorama, 60, 12, 22, 17), EllipseMask(22, 17)},  // cropped to 20 x 16.
      {"c", 3, reference::RandomImage(16, 28, 3, 43)},                // no mask: every block.
  };
  templates[1].band = ElevationBand{.min_elevation = -0.3, .max_elevation = 0.2};
  for (double coverage : {0.5, 0.75, 1.0}) {
    SoftDetectorOptions options;
    options.min_mask_coverage = coverage;
    options.num_bins = 90;
    const SoftDetector detector(options, templates, camera);
    SCOPED_TRACE("min_mask_coverage = " + std::to_string(coverage));
    ExpectAgreement(detector.Detect(panorama),
                    reference::Detect(panorama, camera, templates, options));
  }
}

TEST(SoftDetector, AgreesWithTheReferenceForOtherBlocksSigmasAndColourLevels) {
  // Block 4 has its own HQC kernel, other sizes the general one; sigma 1.5 px is the station's.
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 5, 51);
  const std::vector<SoftTemplate> templates = {{"a", 1, reference::RandomImage(21, 15, 4, 52)},
                                               {"b", 2, Crop(panorama, 240, 30, 30, 18)}};
  struct Case {
    int block;
    double sigma;
    int levels;
  };
  for (const Case& c : {Case{4, 1.5, 4}, Case{3, 1.0, 3}, Case{5, 0.8, 5}}) {
    SoftDetectorOptions options;
    options.block_px = c.block;
    options.sigma_px = c.sigma;
    options.hqc_levels_per_channel = c.levels;
    options.scales = {0.7};  // a resampled level; level 1 has the other tests.
    options.num_bins = 90;
    SCOPED_TRACE("block " + std::to_string(c.block));
    ExpectAgreement(SoftDetector(options, templates, camera).Detect(panorama),
                    reference::Detect(panorama, camera, templates, options));
  }
}

void ExpectSameBits(const SoftDetection& a, const SoftDetection& b) {
  ASSERT_EQ(a.classes.size(), b.classes.size());
  for (size_t k = 0; k < a.classes.size(); ++k) {
    EXPECT_EQ(a.classes[k].heatmap, b.classes[k].heatmap);
    EXPECT_EQ(a.classes[k].hoge, b.classes[k].hoge);
    EXPECT_EQ(a.classes[k].hqc, b.classes[k].hqc);
    EXPECT_EQ(a.classes[k].bearing.values, b.classes[k].bearing.values);
  }
}

TEST(SoftDetector, ReusedWorkspaceOrMoreThreadsGiveTheSameBitsAsAFreshWorkspace) {
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 first = reference::RandomImage(camera.width, camera.height, 5, 61);
  const ImageRgb8 second = reference::RandomImage(camera.width, camera.height, 3, 62);
  const std::vector<SoftTemplate> templates = {{"a", 1, Crop(first, 30, 10, 24, 20)},
                                               {"b", 2, reference::RandomImage(12, 30, 4, 63)}};
  const SoftDetector detector({}, templates, camera);
  SoftDetector::Workspace workspace;
  const SoftDetection fresh = detector.Detect(first, workspace);
  detector.Detect(second, workspace);
  ExpectSameBits(detector.Detect(first, workspace), fresh);
  ExpectSameBits(detector.Detect(first), fresh);                // the detector's own workspace.
  ExpectSameBits(detector.Detect(first, workspace, 2), fresh);  // levels on two threads...
  ExpectSameBits(detector.Detect(first, workspace, 5), fresh);  // ...or one each.
  // A workspace that served a detector of another size.
  PanoramaCamera wide = camera;
  wide.width = 512;
  SoftDetector::Workspace other;
  SoftDetector({}, templates, wide).Detect(reference::RandomImage(512, 64, 4, 64), other);
  ExpectSameBits(detector.Detect(first, other), fresh);
}

TEST(SoftDetector, AgreesWithTheReferenceWithoutFlipsAndInAnElevationBand) {
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 7, 31);
  const std::vector<SoftTemplate> templates = {{"a", 1, reference::RandomImage(16, 24, 5, 32)}};
  SoftDetectorOptions options;
  options.match_mirrored = false;
  options.band_min_elevation = -0.2;
  options.band_max_elevation = 0.5;
  options.num_bins = 400;  // more bins than columns: interpolated.
  const SoftDetector detector(options, templates, camera);
  ExpectAgreement(detector.Detect(panorama),
                  reference::Detect(panorama, camera, templates, options));
}

TEST(SoftDetector, TemplateBandReplacesTheOptionsBandForItsClassOnly) {
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 7, 33);
  const ImageRgb8 image = reference::RandomImage(16, 16, 5, 34);
  const ElevationBand band{0.1, 0.4};
  std::vector<SoftTemplate> templates = {{"banded", 1, image}, {"whole", 2, image}};
  templates[0].band = band;
  const SoftDetection detection = SoftDetector({}, templates, camera).Detect(panorama);
  // The banded class: its 2D heatmap's maxima over the rows inside the band only.
  const ClassHeatmaps& banded = detection.classes[0];
  EXPECT_EQ(banded.bearing.values,
            BandedBearingHeatmap(banded, camera, 4, band, banded.bearing.num_bins()).values);
  // The 2D heatmaps are the same; the other class takes the options' band (the whole column).
  EXPECT_EQ(banded.heatmap.data, detection.classes[1].heatmap.data);
  const ClassHeatmaps& whole = detection.classes[1];
  EXPECT_EQ(whole.bearing.values,
            BandedBearingHeatmap(whole, camera, 4, {-kPi, kPi}, whole.bearing.num_bins()).values);
  EXPECT_NE(banded.bearing.values, whole.bearing.values);
  // An inverted or NaN band is refused, naming the class.
  templates[0].band = ElevationBand{0.4, 0.1};
  try {
    SoftDetector({}, templates, camera);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("banded"));
  }
  templates[0].band = ElevationBand{std::nan(""), 0.1};
  EXPECT_THROW(SoftDetector({}, templates, camera), InputError);
}

TEST(SoftDetector, TemplateAcrossTheSeamPeaksAtTheSeamAndAgreesWithTheReference) {
  const PanoramaCamera camera = SoftDetectorCamera();
  ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 6, 41);
  const ImageRgb8 object = reference::RandomImage(32, 24, 4, 42);
  // Left edge 16 px before the seam: the object's centre is exactly on the seam (bearing pi).
  Paste(object, camera.width - 16, 20, panorama);
  const std::vector<SoftTemplate> templates = {{"object", 1, object}};
  SoftDetectorOptions options;
  options.num_bins = 64;
  const SoftDetector detector(options, templates, camera);
  const SoftDetection fast = detector.Detect(panorama);
  ExpectAgreement(fast, reference::Detect(panorama, camera, templates, options));

  const BearingHeatmap& h = fast.classes[0].bearing;
  const int best =
      static_cast<int>(std::max_element(h.values.begin(), h.values.end()) - h.values.begin());
  EXPECT_LE(std::abs(AngleDifference(h.BearingOfBin(best), kPi)), DegToRad(6.0));
  // Not exactly 1: the template's own filters mirror its borders, the panorama's see neighbours.
  EXPECT_GT(h.values[best], 0.95);
}

TEST(SoftDetector, MirroredObjectIsFoundOnlyWithFlippedTemplates) {
  const PanoramaCamera camera = SoftDetectorCamera();
  ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 6, 51);
  const ImageRgb8 object = reference::RandomImage(32, 24, 4, 52);
  // Centre at pixel (112, 36), the corner of blocks 27..28 x 8..9; an even-sized template centred
  // on a block corner is reported in the cell above and to the left of it.
  Paste(MirrorImage(object), 96, 24, panorama);
  SoftDetectorOptions options;
  options.scales = {1.0};
  const std::vector<SoftTemplate> templates = {{"object", 1, object}};
  const double with_flip =
      SoftDetector(options, templates, camera).Detect(panorama).classes[0].heatmap.at(27, 8);
  options.match_mirrored = false;
  const double without =
      SoftDetector(options, templates, camera).Detect(panorama).classes[0].heatmap.at(27, 8);
  EXPECT_GT(with_flip, 0.95);
  EXPECT_LT(without, 0.5);
}

TEST(SoftDetector, HeatmapValuesLieInZeroOne) {
  const PanoramaCamera camera = SoftDetectorCamera();
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 3, 61);
  const SoftDetector detector({}, {{"a", 1, reference::RandomImage(20, 20, 2, 62)}}, camera);
  const SoftDetection d = detector.Detect(panorama);
  for (float v : d.classes[0].heatmap.data) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_EQ(d.classes[0].bearing.Validate(), "");
}

TEST(SoftDetector, ColumnZeroMapsToTheLastBearingBin) {
  // Column u looks at bearing pi - 2 pi (u + 0.5) / W: column 0 is just below +pi.
  PanoramaCamera camera = SoftDetectorCamera();
  std::vector<float> columns(64, 0.0f);
  columns[0] = 1.0f;
  const BearingHeatmap h = ColumnsToBearingHeatmap(columns, camera, 3, 32);
  EXPECT_EQ(h.class_id, 3);
  EXPECT_EQ(h.values[31], 1.0);
  EXPECT_EQ(std::count(h.values.begin(), h.values.end(), 0.0), 31);
}

// --- Bad input -----------------------------------------------------------------------------

std::string ConstructionError(const ImageRgb8& image) {
  try {
    SoftDetector({}, {{"clock", 1, image}}, SoftDetectorCamera());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SoftDetector, RejectsAnEmptyTemplate) {
  EXPECT_THAT(ConstructionError(ImageRgb8()), HasSubstr("template 'clock' = empty image"));
}

TEST(SoftDetector, RejectsAOnePixelTemplate) {
  EXPECT_THAT(ConstructionError(ImageRgb8(1, 1, 3)),
              HasSubstr("template 'clock' = 1x1 px: expected at least one block, 4x4 px"));
}

TEST(SoftDetector, RejectsATemplateLargerThanThePanorama) {
  EXPECT_THAT(ConstructionError(ImageRgb8(300, 20, 3)),
              HasSubstr("template 'clock' = 300x20 px: expected at most the panorama's 256x64"));
}

TEST(SoftDetector, RejectsAGreyTemplate) {
  EXPECT_THAT(ConstructionError(ImageRgb8(16, 16, 1)), HasSubstr("1 channel(s)"));
}

TEST(SoftDetector, RejectsAGreyOrWrongSizePanorama) {
  const SoftDetector detector({}, {{"clock", 1, ImageRgb8(16, 16, 3)}}, SoftDetectorCamera());
  EXPECT_THROW(detector.Detect(ImageRgb8(256, 64, 1)), InputError);
  EXPECT_THROW(detector.Detect(ImageRgb8(128, 64, 3)), InputError);
  EXPECT_THROW(detector.Detect(ImageRgb8()), InputError);
}

TEST(SoftDetector, RejectsInvalidOptionsListingEach) {
  SoftDetectorOptions options;
  options.block_px = 0;
  options.scales = {1.0, -2.0};
  try {
    SoftDetector(options, {}, SoftDetectorCamera());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("block_px = 0"));
    EXPECT_THAT(e.what(), HasSubstr("scales[1] = -2"));
  }
}

class TemplateFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("semloc_detection_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(TemplateFiles, GreyScalePngIsRejectedNamingTheFile) {
  cv::imwrite((dir_ / "grey.png").string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(3)));
  try {
    ReadTemplateImage(dir_ / "grey.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("grey.png"));
    EXPECT_THAT(e.what(), HasSubstr("1-channel (grey-scale) image: expected an 8-bit RGB"));
  }
}

TEST_F(TemplateFiles, SixteenBitPngIsRejectedNamingTheFile) {
  cv::imwrite((dir_ / "deep.png").string(), cv::Mat(8, 8, CV_16UC3, cv::Scalar(300, 2, 1)));
  try {
    ReadTemplateImage(dir_ / "deep.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("deep.png"));
    EXPECT_THAT(e.what(), HasSubstr("16-bit image: expected an 8-bit RGB template"));
  }
}

TEST_F(TemplateFiles, RgbPngRoundTripsInRgbOrder) {
  cv::imwrite((dir_ / "clock.png").string(), cv::Mat(6, 5, CV_8UC3, cv::Scalar(10, 20, 30)));
  const ImageRgb8 image = ReadTemplateImage(dir_ / "clock.png");
  EXPECT_EQ(image.width, 5);
  EXPECT_EQ(image.at(0, 0, 0), 30);  // OpenCV's BGR -> RGB.
}

TEST_F(TemplateFiles, MissingTemplatesAreAllListed) {
  try {
    ReadTemplates(dir_, {"clock", "trashcan"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_THAT(e.what(), HasSubstr("trashcan.png"));
  }
}

}  // namespace
}  // namespace semloc::detection
