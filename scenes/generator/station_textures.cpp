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

// Travertine ashlar: 2 m x 2 m per tile, courses 0.5 m high, blocks 1 m long, staggered.
cv::Mat Stone(std::mt19937_64& rng) {
  const int n = 512;
  cv::Mat img = Canvas(n, n, Rgb(206, 190, 160));
  Modulate(img, ValueNoise(n, n, 8, rng), 0.18);
  Modulate(img, ValueNoise(n, n, 32, rng), 0.10);
  const int course = n / 4, block = n / 2;
  for (int r = 0; r < 4; ++r) {
    // Each block slightly different in tone, like real cut stone.
    for (int b = 0; b < 3; ++b) {
      const int x0 = (r % 2) * block / 2 + (b - 1) * block;
      const double tone = 0.94 + 0.12 * Uniform01(rng);
      cv::Rect rect(std::max(0, x0), r * course, std::min(n, x0 + block) - std::max(0, x0), course);
      if (rect.width <= 0) continue;
      img(rect) *= tone;
    }
  }
  for (int r = 0; r < 4; ++r) {
    cv::line(img, {0, r * course}, {n, r * course}, Rgb(150, 136, 112), 3);
    for (int b = 0; b < 3; ++b) {
      const int x = (r % 2) * block / 2 + b * block;
      if (x < n) cv::line(img, {x, r * course}, {x, (r + 1) * course}, Rgb(150, 136, 112), 3);
    }
  }
  Grain(img, rng, 4);
  return img;
}

// Marble floor: a 4 m tile of 4 x 4 squares (1 m) in a cream/rose checkerboard with a dark
// diamond inlay at every other crossing and thin joints. Low contrast, like worn marble.
cv::Mat FloorTiles(std::mt19937_64& rng) {
  const int n = 512, t = n / 4;
  cv::Mat img = Canvas(n, n, Rgb(226, 216, 196));
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      if ((x + y) % 2) img(cv::Rect(x * t, y * t, t, t)).setTo(Rgb(186, 150, 130));
    }
  }
  Modulate(img, ValueNoise(n, n, 16, rng), 0.16);
  for (int y = 0; y <= 4; y += 2) {
    for (int x = 0; x <= 4; x += 2) {
      const cv::Point c(x * t, y * t);
      const std::vector<cv::Point> diamond = {
          {c.x, c.y - 22}, {c.x + 22, c.y}, {c.x, c.y + 22}, {c.x - 22, c.y}};
      cv::fillConvexPoly(img, diamond, Rgb(48, 48, 52), cv::LINE_AA);
    }
  }
  for (int i = 0; i <= 4; ++i) {
    cv::line(img, {i * t, 0}, {i * t, n}, Rgb(120, 110, 96), 2);
    cv::line(img, {0, i * t}, {n, i * t}, Rgb(120, 110, 96), 2);
  }
  Grain(img, rng, 3);
  return img;
}

// One ceiling coffer (4 m): gilded frame, stepped mouldings, deep red field and a rosette.
cv::Mat Coffer(std::mt19937_64& rng) {
  const int n = 256;
  cv::Mat img = Canvas(n, n, Rgb(196, 160, 92));
  cv::rectangle(img, {18, 18}, {n - 19, n - 19}, Rgb(160, 126, 70), cv::FILLED);
  cv::rectangle(img, {34, 34}, {n - 35, n - 35}, Rgb(214, 184, 120), cv::FILLED);
  cv::rectangle(img, {44, 44}, {n - 45, n - 45}, Rgb(132, 42, 36), cv::FILLED);
  const cv::Point c(n / 2, n / 2);
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    cv::ellipse(img, Polar(c, 26, a), {18, 8}, -a * 180 / kPi + 90, 0, 360, Rgb(214, 176, 96),
                cv::FILLED, cv::LINE_AA);
  }
  cv::circle(img, c, 14, Rgb(236, 206, 130), cv::FILLED, cv::LINE_AA);
  Modulate(img, ValueNoise(n, n, 8, rng), 0.12);
  return img;
}

// An arched window's glazing: light sky-blue panes with slight vertical gradient, dark metal
// mullions in a 4 x 8 grid.
cv::Mat Window(std::mt19937_64& rng) {
  const int w = 256, h = 512;
  cv::Mat img = Canvas(w, h, Rgb(0, 0, 0));
  VerticalGradient(img, {0, 0, w, h}, Rgb(222, 236, 250), Rgb(170, 200, 230));
  Modulate(img, ValueNoise(w, h, 6, rng), 0.10);
  for (int i = 0; i <= 4; ++i) {
    const int x = std::clamp(i * w / 4, 3, w - 4);
    cv::line(img, {x, 0}, {x, h}, Rgb(58, 62, 66), i % 2 ? 5 : 8);
  }
  for (int i = 0; i <= 8; ++i) {
    const int y = std::clamp(i * h / 8, 3, h - 4);
    cv::line(img, {0, y}, {w, y}, Rgb(58, 62, 66), i % 2 ? 5 : 8);
  }
  return img;
}

// Swiss-style station clock dial: white face, black hour bars and minute ticks, black hands,
// red seconds hand with the round paddle. The disc fills the image's inscribed circle.
cv::Mat StationClockFace() {
  const int n = 512;
  const cv::Point c(n / 2, n / 2);
  cv::Mat img = Canvas(n, n, Rgb(40, 40, 42));
  cv::circle(img, c, 252, Rgb(246, 246, 242), cv::FILLED, cv::LINE_AA);
  for (int m = 0; m < 60; ++m) {
    const double a = m * 2 * kPi / 60;
    if (m % 5 == 0) {
      cv::line(img, Polar(c, 176, a), Polar(c, 236, a), Rgb(10, 10, 10), 18);
    } else {
      cv::line(img, Polar(c, 218, a), Polar(c, 236, a), Rgb(10, 10, 10), 6);
    }
  }
  // 10:08:36 — the classic advertising time keeps the hands clear of each other.
  Hand(img, c, (10 + 8.0 / 60) / 12 * 2 * kPi, 36, 140, 26, Rgb(10, 10, 10));
  Hand(img, c, 8.0 / 60 * 2 * kPi, 40, 222, 18, Rgb(10, 10, 10));
  const double sec = 36.0 / 60 * 2 * kPi;
  Hand(img, c, sec, 60, 150, 5, Rgb(200, 20, 20));
  cv::circle(img, Polar(c, 150, sec), 22, Rgb(200, 20, 20), cv::FILLED, cv::LINE_AA);
  cv::circle(img, c, 10, Rgb(200, 20, 20), cv::FILLED, cv::LINE_AA);
  return img;
}

struct BinStyle {
  cv::Scalar band;
  cv::Scalar body;
  std::string label;
};

// Wraps around the bin (u around the axis). Labels sit at u = 0.25 and 0.75, which the mesh
// turns to face +x and -x.
cv::Mat Trashcan(const BinStyle& style, std::mt19937_64& rng) {
  const int w = 512, h = 256;
  cv::Mat img = Canvas(w, h, style.body);
  // Brushed metal: fine vertical streaks.
  for (int x = 0; x < w; ++x) {
    const double d = (Uniform01(rng) - 0.5) * 18;
    cv::line(img, {x, 0}, {x, h}, style.body + cv::Scalar(d, d, d));
  }
  // Ribs near the top and bottom like a pressed steel bin.
  for (int y : {18, 30, h - 20}) cv::line(img, {0, y}, {w, y}, style.body * 0.7, 3);
  cv::rectangle(img, {0, 44}, {w, 108}, style.band, cv::FILLED);
  for (int k : {1, 3}) {
    const int cx = k * w / 4;
    CentredText(img, style.label, {cx, 76}, 1.1, Rgb(250, 250, 250), 2, 200);
    // Pictogram: a simple tossing figure is too fine at 20 px; a white circle-arrow reads.
    cv::ellipse(img, {cx, 160}, {26, 26}, 0, 30, 330, style.band, 7, cv::LINE_AA);
    cv::fillConvexPoly(img, std::vector<cv::Point>{{cx + 22, 138}, {cx + 36, 150}, {cx + 16, 154}},
                       style.band, cv::LINE_AA);
  }
  return img;
}

cv::Mat PayphonePanel() {
  const int w = 256, h = 512;
  cv::Mat img = Canvas(w, h, Rgb(176, 180, 184));
  for (int x = 0; x < w; x += 2) cv::line(img, {x, 0}, {x, h}, Rgb(168, 172, 176));
  // Display, coin slot, card slot.
  cv::rectangle(img, {40, 40}, {216, 100}, Rgb(30, 30, 32), cv::FILLED);
  cv::rectangle(img, {48, 48}, {208, 92}, Rgb(120, 170, 120), cv::FILLED);
  cv::putText(img, "INSERT COIN", {56, 78}, cv::FONT_HERSHEY_SIMPLEX, 0.6, Rgb(20, 40, 20), 1,
              cv::LINE_AA);
  cv::rectangle(img, {176, 124}, {186, 170}, Rgb(20, 20, 20), cv::FILLED);
  cv::rectangle(img, {60, 130}, {150, 140}, Rgb(20, 20, 20), cv::FILLED);
  // 4 x 3 keypad of chrome buttons.
  const char* keys = "123456789*0#";
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 3; ++k) {
      const cv::Point p(72 + k * 56, 210 + r * 56);
      cv::rectangle(img, p - cv::Point(20, 20), p + cv::Point(20, 20), Rgb(60, 62, 66), cv::FILLED);
      cv::rectangle(img, p - cv::Point(17, 17), p + cv::Point(17, 17), Rgb(214, 216, 220),
                    cv::FILLED);
      CentredText(img, std::string(1, keys[r * 3 + k]), p, 0.8, Rgb(20, 20, 20), 2);
    }
  }
  // Coin return.
  cv::rectangle(img, {88, 440}, {168, 490}, Rgb(50, 50, 54), cv::FILLED);
  cv::rectangle(img, {96, 448}, {160, 482}, Rgb(20, 20, 22), cv::FILLED);
  return img;
}

cv::Mat PayphoneSign() {
  const int w = 256, h = 64;
  cv::Mat img = Canvas(w, h, Rgb(20, 70, 160));
  CentredText(img, "TELEPHONE", {w / 2, h / 2}, 1.0, Rgb(250, 250, 250), 2, w - 20);
  return img;
}

// Front of a ticket vending machine: brand stripe, touch screen with a blue UI, card reader,
// coin slot, ticket tray.
cv::Mat TicketMachineFront() {
  const int w = 256, h = 512;
  cv::Mat img = Canvas(w, h, Rgb(200, 204, 208));
  cv::rectangle(img, {0, 0}, {w, 56}, Rgb(196, 28, 36), cv::FILLED);
  CentredText(img, "TICKETS", {w / 2, 28}, 1.2, Rgb(255, 255, 255), 2, w - 30);
  cv::rectangle(img, {0, 56}, {w, 64}, Rgb(24, 60, 140), cv::FILLED);
  // Screen bezel and UI.
  cv::rectangle(img, {26, 84}, {230, 244}, Rgb(28, 28, 30), cv::FILLED);
  VerticalGradient(img, {36, 94, 185, 141}, Rgb(40, 110, 210), Rgb(20, 60, 150));
  cv::rectangle(img, {36, 94}, {220, 114}, Rgb(10, 40, 110), cv::FILLED);
  cv::putText(img, "Select destination", {44, 109}, cv::FONT_HERSHEY_SIMPLEX, 0.42,
              Rgb(255, 255, 255), 1, cv::LINE_AA);
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 2; ++k) {
      const cv::Rect b(46 + k * 88, 124 + r * 36, 78, 28);
      cv::rectangle(img, b, r == 2 && k == 1 ? Rgb(250, 200, 40) : Rgb(235, 240, 250), cv::FILLED);
    }
  }
  // Card reader with green light, keypad, coin slot.
  cv::rectangle(img, {40, 270}, {110, 300}, Rgb(40, 40, 44), cv::FILLED);
  cv::rectangle(img, {48, 282}, {102, 288}, Rgb(10, 10, 10), cv::FILLED);
  cv::circle(img, {118, 285}, 5, Rgb(40, 220, 60), cv::FILLED);
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 3; ++k) {
      cv::rectangle(img, cv::Rect(150 + k * 22, 266 + r * 18, 18, 14), Rgb(90, 92, 96), cv::FILLED);
    }
  }
  cv::rectangle(img, {60, 340}, {70, 380}, Rgb(20, 20, 20), cv::FILLED);
  cv::putText(img, "COINS", {80, 366}, cv::FONT_HERSHEY_SIMPLEX, 0.5, Rgb(40, 40, 40), 1,
              cv::LINE_AA);
  // Ticket and change tray.
  cv::rectangle(img, {50, 410}, {206, 470}, Rgb(60, 62, 66), cv::FILLED);
  cv::rectangle(img, {60, 420}, {196, 462}, Rgb(16, 16, 18), cv::FILLED);
  cv::rectangle(img, {0, 490}, {w, h}, Rgb(60, 62, 66), cv::FILLED);
  return img;
}

struct PosterStyle {
  cv::Scalar top, bottom, ink;
  std::string headline, subline;
  int motif;
};

cv::Mat Poster(const PosterStyle& style, std::mt19937_64& rng) {
  const int w = 256, h = 384;
  cv::Mat img = Canvas(w, h, style.top);
  VerticalGradient(img, {0, 0, w, h}, style.top, style.bottom);
  const cv::Point c(w / 2, 190);
  switch (style.motif) {
    case 0:  // City skyline at dusk.
      cv::circle(img, {180, 130}, 40, Rgb(255, 220, 120), cv::FILLED, cv::LINE_AA);
      for (int x = 0; x < w; x += 22) {
        const int top = 200 + UniformInt(rng, 0, 70);
        cv::rectangle(img, {x, top}, {x + 18, 300}, Rgb(40, 30, 60), cv::FILLED);
      }
      break;
    case 1:  // Coffee cup.
      cv::rectangle(img, {c.x - 50, c.y - 40}, {c.x + 40, c.y + 50}, Rgb(250, 250, 245),
                    cv::FILLED);
      cv::circle(img, {c.x + 52, c.y}, 22, Rgb(250, 250, 245), 10, cv::LINE_AA);
      for (int k = 0; k < 3; ++k) {
        cv::ellipse(img, {c.x - 25 + k * 25, c.y - 75}, {8, 22}, 0, 0, 360, Rgb(240, 230, 220), 3,
                    cv::LINE_AA);
      }
      break;
    case 2:  // Big discount roundel.
      cv::circle(img, c, 90, Rgb(255, 240, 40), cv::FILLED, cv::LINE_AA);
      CentredText(img, "-50%", c, 2.0, Rgb(200, 20, 30), 4, 160);
      break;
    case 3:  // Train nose.
      cv::ellipse(img, {c.x, c.y + 10}, {110, 60}, 0, 180, 360, Rgb(230, 232, 236), cv::FILLED,
                  cv::LINE_AA);
      cv::rectangle(img, {c.x - 110, c.y + 10}, {c.x + 110, c.y + 70}, Rgb(230, 232, 236),
                    cv::FILLED);
      cv::rectangle(img, {c.x - 80, c.y - 20}, {c.x + 80, c.y + 10}, Rgb(30, 40, 70), cv::FILLED);
      cv::rectangle(img, {c.x - 110, c.y + 40}, {c.x + 110, c.y + 50}, Rgb(200, 30, 40),
                    cv::FILLED);
      break;
    default:  // Concert lights.
      for (int k = 0; k < 14; ++k) {
        const cv::Point p(UniformInt(rng, 20, w - 20), UniformInt(rng, 100, 290));
        cv::circle(img, p, UniformInt(rng, 6, 26),
                   Rgb(UniformInt(rng, 150, 255), UniformInt(rng, 80, 255), 255), cv::FILLED,
                   cv::LINE_AA);
      }
      break;
  }
  CentredText(img, style.headline, {w / 2, 48}, 1.4, style.ink, 3, w - 24);
  CentredText(img, style.subline, {w / 2, 340}, 0.8, style.ink, 2, w - 30);
  Grain(img, rng, 3);
  return img;
}

struct Outfit {
  cv::Scalar skin, hair, top, bottom;
};

// Atlas for people: 2 x 2 regions (face/skin top-left, hair top-right, top garment
// bottom-left, trousers/skirt bottom-right). Rows run top to bottom; the mesh maps v up.
cv::Mat Person(const Outfit& outfit) {
  const int n = 256, q = n / 2;
  cv::Mat img = Canvas(n, n, outfit.skin);
  img(cv::Rect(q, 0, q, q)).setTo(outfit.hair);
  img(cv::Rect(0, q, q, q)).setTo(outfit.top);
  img(cv::Rect(q, q, q, q)).setTo(outfit.bottom);
  // A zip/placket line and a collar make the torso read as clothing.
  cv::line(img, {q / 2, q}, {q / 2, n}, outfit.top * 0.6, 4);
  cv::line(img, {0, q + 8}, {q, q + 8}, outfit.top * 0.7, 6);
  return img;
}

// Wood grain; `planks` adds the joints of four planks per tile (benches, panelling).

cv::Mat Kiosk(const std::string& sign, const cv::Scalar& sign_colour, std::mt19937_64& rng) {
  const int w = 512, h = 256;
  cv::Mat img = Canvas(w, h, Rgb(70, 50, 36));
  cv::rectangle(img, {0, 0}, {w, 70}, sign_colour, cv::FILLED);
  CentredText(img, sign, {w / 2, 36}, 1.8, Rgb(255, 255, 255), 3, w - 60);
  // Shelves of colourful goods behind the counter.
  for (int row = 0; row < 3; ++row) {
    for (int x = 8; x < w - 20;) {
      const int wid = UniformInt(rng, 14, 30);
      const cv::Scalar col(UniformInt(rng, 40, 250), UniformInt(rng, 40, 250),
                           UniformInt(rng, 40, 250));
      cv::rectangle(img, {x, 84 + row * 40}, {x + wid - 3, 116 + row * 40}, col, cv::FILLED);
      x += wid;
    }
  }
  cv::rectangle(img, {0, 210}, {w, h}, Rgb(150, 110, 70), cv::FILLED);
  return img;
}

cv::Mat DepartureBoard() {
  const int w = 512, h = 160;
  cv::Mat img = Canvas(w, h, Rgb(16, 16, 18));
  cv::putText(img, "DEPARTURES", {12, 26}, cv::FONT_HERSHEY_SIMPLEX, 0.8, Rgb(255, 255, 255), 2,
              cv::LINE_AA);
  const std::array<const char*, 5> rows = {"08:15 NEW YORK       3", "08:22 HARRISBURG     7",
                                           "08:40 WASHINGTON     5", "09:05 PITTSBURGH     1",
                                           "09:12 BOSTON         4"};
  for (size_t i = 0; i < rows.size(); ++i) {
    cv::putText(img, rows[i], {12, 56 + static_cast<int>(i) * 24}, cv::FONT_HERSHEY_SIMPLEX, 0.7,
                Rgb(255, 190, 40), 2, cv::LINE_AA);
  }
  return img;
}

}  // namespace

void DrawStationTextures(std::mt19937_64& rng, std::map<std::string, cv::Mat>& t) {
  t["stone.png"] = Stone(rng);
  t["floor_tiles.png"] = FloorTiles(rng);
  t["coffer.png"] = Coffer(rng);
  t["window.png"] = Window(rng);
  t["station_clock_face.png"] = StationClockFace();
  const std::array<BinStyle, 4> bins = {{{Rgb(30, 110, 60), Rgb(150, 154, 158), "TRASH"},
                                         {Rgb(30, 80, 170), Rgb(150, 154, 158), "RECYCLE"},
                                         {Rgb(230, 180, 20), Rgb(60, 62, 66), "PAPER"},
                                         {Rgb(190, 30, 30), Rgb(150, 154, 158), "CANS"}}};
  for (size_t i = 0; i < bins.size(); ++i) {
    t[i == 0 ? "trashcan.png" : "trashcan_v" + std::to_string(i) + ".png"] = Trashcan(bins[i], rng);
  }
  t["payphone_panel.png"] = PayphonePanel();
  t["payphone_sign.png"] = PayphoneSign();
  t["ticket_machine_front.png"] = TicketMachineFront();
  const std::array<PosterStyle, 5> posters = {{
      {Rgb(250, 140, 60), Rgb(120, 40, 90), Rgb(255, 255, 255), "PHILADELPHIA", "visit the city",
       0},
      {Rgb(110, 70, 40), Rgb(60, 36, 20), Rgb(250, 230, 200), "COFFEE", "fresh every morning", 1},
      {Rgb(210, 30, 40), Rgb(150, 10, 20), Rgb(255, 255, 255), "SALE", "this week only", 2},
      {Rgb(40, 90, 180), Rgb(10, 30, 80), Rgb(255, 255, 255), "EXPRESS", "New York 75 min", 3},
      {Rgb(90, 30, 130), Rgb(20, 10, 40), Rgb(255, 230, 90), "CONCERT", "saturday 8 pm", 4},
  }};
  for (size_t i = 0; i < posters.size(); ++i) {
    t[i == 0 ? "poster.png" : "poster_v" + std::to_string(i) + ".png"] = Poster(posters[i], rng);
  }
  const std::array<Outfit, 6> outfits = {{
      {Rgb(224, 180, 150), Rgb(90, 60, 40), Rgb(30, 40, 80), Rgb(90, 90, 96)},
      {Rgb(240, 200, 170), Rgb(220, 190, 120), Rgb(180, 30, 40), Rgb(30, 30, 34)},
      {Rgb(140, 96, 70), Rgb(20, 18, 18), Rgb(40, 110, 60), Rgb(50, 70, 120)},
      {Rgb(200, 150, 120), Rgb(60, 40, 30), Rgb(236, 236, 230), Rgb(170, 150, 110)},
      {Rgb(230, 190, 160), Rgb(120, 70, 30), Rgb(240, 200, 30), Rgb(30, 40, 70)},
      {Rgb(110, 76, 56), Rgb(30, 24, 20), Rgb(26, 26, 28), Rgb(60, 60, 64)},
  }};
  for (size_t i = 0; i < outfits.size(); ++i) {
    t[i == 0 ? "person.png" : "person_v" + std::to_string(i) + ".png"] = Person(outfits[i]);
  }
  t["wood.png"] = Wood(rng, Rgb(140, 92, 52));
  const std::array<std::pair<const char*, cv::Scalar>, 3> kiosks = {
      {{"NEWS", Rgb(20, 60, 140)}, {"CAFE", Rgb(120, 60, 30)}, {"FLOWERS", Rgb(40, 120, 60)}}};
  for (size_t i = 0; i < kiosks.size(); ++i) {
    t[i == 0 ? "kiosk.png" : "kiosk_v" + std::to_string(i) + ".png"] =
        Kiosk(kiosks[i].first, kiosks[i].second, rng);
  }
  t["departure_board.png"] = DepartureBoard();
}

}  // namespace semloc::scenes::generator
