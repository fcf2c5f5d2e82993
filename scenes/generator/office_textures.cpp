#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "scenes/generator/paint.h"
#include "scenes/generator/texture_sets.h"
#include "scenes/generator/textures.h"

namespace semloc::scenes::generator {
namespace {

using namespace paint;

cv::Mat BookSpines(std::mt19937_64& rng, const std::vector<cv::Scalar>& palette) {
  const int w = 512, h = 256;
  cv::Mat img = Canvas(w, h, Rgb(40, 32, 26));
  for (int x = 0; x < w;) {
    const int wid = UniformInt(rng, 10, 28);
    const int top = UniformInt(rng, 20, 80);
    const cv::Scalar col = palette[UniformInt(rng, 0, static_cast<int>(palette.size()) - 1)] *
                           (0.8 + 0.4 * Uniform01(rng));
    const int right = std::min(w - 1, x + wid - 2);
    cv::rectangle(img, {x, top}, {right, h}, col, cv::FILLED);
    const cv::Scalar band = Uniform01(rng) < 0.5 ? Rgb(210, 180, 90) : col * 0.5;
    cv::rectangle(img, {x, top + 14}, {right, top + 20}, band, cv::FILLED);
    cv::rectangle(img, {x, h - 30}, {right, h - 24}, band, cv::FILLED);
    x += wid;
  }
  Grain(img, rng, 4);
  return img;
}

cv::Mat Carpet(std::mt19937_64& rng) {
  const int n = 256;
  cv::Mat img = Canvas(n, n, Rgb(96, 104, 118));
  Modulate(img, ValueNoise(n, n, 16, rng), 0.2);
  Grain(img, rng, 10);
  cv::rectangle(img, {0, 0}, {n - 1, n - 1}, Rgb(84, 90, 102), 2);
  return img;
}

cv::Mat CeilingTiles(std::mt19937_64& rng) {
  const int n = 256;
  cv::Mat img = Canvas(n, n, Rgb(236, 236, 230));
  Grain(img, rng, 6);
  for (int i = 0; i < 2; ++i) {
    cv::line(img, {i * n / 2, 0}, {i * n / 2, n}, Rgb(180, 182, 184), 4);
    cv::line(img, {0, i * n / 2}, {n, i * n / 2}, Rgb(180, 182, 184), 4);
  }
  return img;
}

cv::Mat MonitorScreen() {
  const int w = 256, h = 160;
  cv::Mat img = Canvas(w, h, Rgb(0, 0, 0));
  VerticalGradient(img, {0, 0, w, h}, Rgb(40, 100, 180), Rgb(20, 50, 110));
  cv::rectangle(img, {30, 20}, {170, 110}, Rgb(245, 245, 245), cv::FILLED);
  cv::rectangle(img, {30, 20}, {170, 32}, Rgb(60, 120, 200), cv::FILLED);
  for (int y = 44; y < 104; y += 10) cv::line(img, {40, y}, {150, y}, Rgb(90, 90, 90), 2);
  cv::rectangle(img, {140, 60}, {230, 130}, Rgb(250, 250, 250), cv::FILLED);
  cv::rectangle(img, {140, 60}, {230, 72}, Rgb(200, 80, 60), cv::FILLED);
  cv::rectangle(img, {0, h - 14}, {w, h}, Rgb(30, 30, 36), cv::FILLED);
  return img;
}

cv::Mat PcFront() {
  const int w = 128, h = 256;
  cv::Mat img = Canvas(w, h, Rgb(40, 42, 46));
  cv::rectangle(img, {14, 20}, {114, 44}, Rgb(24, 24, 26), cv::FILLED);
  cv::rectangle(img, {14, 52}, {114, 76}, Rgb(24, 24, 26), cv::FILLED);
  cv::circle(img, {64, 120}, 10, Rgb(70, 140, 255), 3, cv::LINE_AA);
  for (int y = 160; y < 240; y += 8) cv::line(img, {20, y}, {108, y}, Rgb(28, 28, 30), 3);
  return img;
}

cv::Mat AirCleanerFront() {
  const int w = 256, h = 512;
  cv::Mat img = Canvas(w, h, Rgb(238, 240, 240));
  cv::rectangle(img, {24, 30}, {232, 100}, Rgb(220, 224, 226), cv::FILLED);
  CentredText(img, "AIR PURE", {w / 2, 50}, 0.8, Rgb(80, 130, 170), 2);
  for (int k = 0; k < 4; ++k)
    cv::circle(img, {70 + k * 38, 82}, 6, k == 1 ? Rgb(60, 200, 120) : Rgb(150, 160, 170),
               cv::FILLED);
  for (int y = 140; y < 480; y += 12) {
    cv::rectangle(img, {30, y}, {226, y + 5}, Rgb(150, 156, 160), cv::FILLED);
  }
  return img;
}

cv::Mat PrinterFront() {
  const int w = 256, h = 256;
  cv::Mat img = Canvas(w, h, Rgb(214, 214, 210));
  cv::rectangle(img, {0, 0}, {w, 60}, Rgb(60, 62, 66), cv::FILLED);  // Output slot shadow.
  cv::rectangle(img, {16, 8}, {160, 40}, Rgb(230, 230, 226), cv::FILLED);
  cv::rectangle(img, {176, 10}, {236, 44}, Rgb(30, 60, 90), cv::FILLED);  // Control screen.
  cv::putText(img, "LaserPrint 4000", {16, 92}, cv::FONT_HERSHEY_SIMPLEX, 0.55, Rgb(70, 70, 70), 1,
              cv::LINE_AA);
  for (int k = 0; k < 2; ++k) {  // Paper trays.
    const int y = 120 + k * 64;
    cv::rectangle(img, {10, y}, {246, y + 54}, Rgb(196, 196, 192), cv::FILLED);
    cv::rectangle(img, {96, y + 20}, {160, y + 30}, Rgb(90, 90, 90), cv::FILLED);
  }
  return img;
}

cv::Mat WallClockFace() {
  const int n = 256;
  const cv::Point c(n / 2, n / 2);
  cv::Mat img = Canvas(n, n, Rgb(20, 20, 22));
  cv::circle(img, c, 126, Rgb(250, 250, 248), cv::FILLED, cv::LINE_AA);
  for (int h = 1; h <= 12; ++h) {
    const double a = h * 2 * kPi / 12;
    CentredText(img, std::to_string(h), Polar(c, 100, a), 0.75, Rgb(20, 20, 20), 2);
  }
  for (int m = 0; m < 60; ++m) {
    cv::line(img, Polar(c, 118, m * 2 * kPi / 60), Polar(c, 123, m * 2 * kPi / 60), Rgb(30, 30, 30),
             1);
  }
  Hand(img, c, (3 + 40.0 / 60) / 12 * 2 * kPi, 10, 60, 8, Rgb(20, 20, 20));
  Hand(img, c, 40.0 / 60 * 2 * kPi, 14, 92, 5, Rgb(20, 20, 20));
  Hand(img, c, 12.0 / 60 * 2 * kPi, 18, 100, 2, Rgb(210, 30, 30));
  cv::circle(img, c, 6, Rgb(20, 20, 20), cv::FILLED, cv::LINE_AA);
  return img;
}

cv::Mat DoorFront(std::mt19937_64& rng) {
  const int w = 256, h = 512;
  cv::Mat img = Wood(rng, Rgb(150, 108, 70));
  cv::resize(img, img, {w, h});
  for (int k = 0; k < 2; ++k) {
    const cv::Rect panel(36, 40 + k * 236, w - 72, 196);
    cv::rectangle(img, panel, Rgb(110, 76, 48), 6);
  }
  return img;
}

cv::Mat Mug(const cv::Scalar& colour, const std::string& logo) {
  const int w = 256, h = 128;
  cv::Mat img = Canvas(w, h, colour);
  if (logo.empty()) return img;
  for (int k : {1, 3}) CentredText(img, logo, {k * w / 4, h / 2}, 0.9, Rgb(250, 250, 250), 2, 90);
  return img;
}

cv::Mat PaperCup() {
  const int w = 256, h = 128;
  cv::Mat img = Canvas(w, h, Rgb(246, 244, 238));
  cv::rectangle(img, {0, 30}, {w, 80}, Rgb(150, 110, 70), cv::FILLED);
  for (int k : {1, 3})
    cv::circle(img, {k * w / 4, 55}, 18, Rgb(20, 120, 70), cv::FILLED, cv::LINE_AA);
  return img;
}

cv::Mat Whiteboard(std::mt19937_64& rng) {
  const int w = 512, h = 256;
  cv::Mat img = Canvas(w, h, Rgb(246, 248, 250));
  const std::array<cv::Scalar, 3> inks = {Rgb(30, 60, 180), Rgb(200, 40, 40), Rgb(30, 30, 30)};
  for (int k = 0; k < 9; ++k) {
    std::vector<cv::Point> stroke;
    int x = UniformInt(rng, 20, 300), y = UniformInt(rng, 30, 220);
    for (int s = 0; s < 8; ++s) {
      stroke.push_back({x, y});
      x += UniformInt(rng, 8, 24);
      y += UniformInt(rng, -10, 10);
    }
    cv::polylines(img, stroke, false, inks[k % 3], 3, cv::LINE_AA);
  }
  cv::rectangle(img, {0, 0}, {w - 1, h - 1}, Rgb(170, 174, 178), 8);
  return img;
}

}  // namespace

void DrawOfficeTextures(std::mt19937_64& rng, std::map<std::string, cv::Mat>& t) {
  const std::array<std::vector<cv::Scalar>, 3> palettes = {{
      {Rgb(150, 30, 30), Rgb(30, 60, 130), Rgb(30, 100, 50), Rgb(200, 170, 60), Rgb(230, 230, 220)},
      {Rgb(20, 20, 20), Rgb(240, 240, 235), Rgb(200, 60, 30), Rgb(60, 140, 190)},
      {Rgb(110, 60, 30), Rgb(160, 120, 70), Rgb(90, 20, 30), Rgb(40, 60, 40), Rgb(210, 200, 170)},
  }};
  for (size_t i = 0; i < palettes.size(); ++i) {
    t[i == 0 ? "book_spines.png" : "book_spines_v" + std::to_string(i) + ".png"] =
        BookSpines(rng, palettes[i]);
  }
  t["carpet.png"] = Carpet(rng);
  t["ceiling_tiles.png"] = CeilingTiles(rng);
  t["monitor_screen.png"] = MonitorScreen();
  t["pc_front.png"] = PcFront();
  t["air_cleaner_front.png"] = AirCleanerFront();
  t["printer_front.png"] = PrinterFront();
  t["wall_clock_face.png"] = WallClockFace();
  t["door.png"] = DoorFront(rng);
  t["mug.png"] = Mug(Rgb(30, 80, 160), "LAB");
  t["mug_v1.png"] = Mug(Rgb(200, 40, 40), "I <3 ROS");
  t["mug_v2.png"] = Mug(Rgb(245, 245, 240), "");
  t["cup.png"] = PaperCup();
  t["whiteboard.png"] = Whiteboard(rng);
  t["desk_wood.png"] = Wood(rng, Rgb(196, 160, 118), /*planks=*/false);
}

}  // namespace semloc::scenes::generator
