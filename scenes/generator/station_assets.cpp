#include <cmath>
#include <numbers>

#include "scenes/generator/assets.h"
#include "scenes/generator/shapes.h"

namespace semloc::scenes::generator {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

Vector3d Rgb(int r, int g, int b) { return Vector3d(r, g, b) / 255.0; }

// Station hall (seed 000: 88 m x 41 m, 29 m high). Origin at the south-west floor corner,
// x along the long side, y across, so the scene's floor is [0, 88] x [0, 41]. Pillars stand
// separately (pillar.obj) so that scenes can move or drop them.
AssetMesh Hall(const StationLayout& layout) {
  AssetMesh m("hall");
  m.Material("stone", Vector3d::Ones(), "stone.png");
  m.Material("stone_trim", Rgb(228, 214, 186));
  m.Material("floor", Vector3d::Ones(), "floor_tiles.png");
  m.Material("coffer", Vector3d::Ones(), "coffer.png");
  m.Material("gilt", Rgb(196, 160, 92));
  m.Material("glass", Vector3d::Ones(), "window.png", Vector3d(0.55, 0.6, 0.66));
  m.Material("doorway", Rgb(22, 20, 20));
  m.Material("door_bronze", Rgb(92, 70, 40));
  m.Material("blind_arch", Rgb(176, 164, 140));

  const double length = layout.length, width = layout.width, height = layout.height;
  const double wall = 1.0;  // thickness, outside the floor rectangle.
  m.Add("floor", "floor", BoxSpan(-wall, length + wall, -wall, width + wall, -0.3, 0.0, {4.0}));
  m.Add("walls", "stone", BoxSpan(-wall, length + wall, -wall, 0.0, 0.0, height, {2.0}));
  m.Add("walls", "stone", BoxSpan(-wall, length + wall, width, width + wall, 0.0, height, {2.0}));
  m.Add("walls", "stone", BoxSpan(-wall, 0.0, 0.0, width, 0.0, height, {2.0}));
  m.Add("walls", "stone", BoxSpan(length, length + wall, 0.0, width, 0.0, height, {2.0}));
  m.Add("ceiling", "coffer",
        BoxSpan(-wall, length + wall, -wall, width + wall, height, height + 0.5, {4.0}));

  // Cornice and a lower string course around the hall, so the walls read as architecture.
  const double cornice_z = 24.5;
  for (double z0 : {cornice_z, 9.0}) {
    const double depth = z0 == cornice_z ? 1.2 : 0.35, h = z0 == cornice_z ? 1.4 : 0.5;
    m.Add("cornice", "stone_trim", BoxSpan(0.0, length, 0.0, depth, z0, z0 + h));
    m.Add("cornice", "stone_trim", BoxSpan(0.0, length, width - depth, width, z0, z0 + h));
    m.Add("cornice", "stone_trim", BoxSpan(0.0, depth, depth, width - depth, z0, z0 + h));
    m.Add("cornice", "stone_trim",
          BoxSpan(length - depth, length, depth, width - depth, z0, z0 + h));
  }
  // Deep transverse beams at the pillar lines and three longitudinal ones: the coffered
  // ceiling seen from the floor.
  for (double x : layout.pillar_x) {
    m.Add("beams", "gilt", BoxSpan(x - 0.7, x + 0.7, 0.0, width, height - 1.6, height));
  }
  for (double y : {width / 4, width / 2, 3 * width / 4}) {
    m.Add("beams", "gilt", BoxSpan(0.0, length, y - 0.5, y + 0.5, height - 1.0, height));
  }

  // Long walls: in every bay between pillars an arched clerestory window above an arched
  // doorway (dark recess with bronze doors).
  auto add_arch = [&](const Eigen::Affine3d& frame, double opening_w, double spring, double base,
                      const std::string& fill_material, double band) {
    const Eigen::Affine3d at = frame * Eigen::Translation3d(0, base, 0);
    const std::string fill_part = fill_material == "glass"     ? "windows"
                                  : fill_material == "doorway" ? "doorways"
                                                               : "blind_arches";
    m.Add(fill_part, fill_material,
          Transformed(Extrusion(ArchOutline(opening_w, spring, 16), 0.0, 0.04), at));
    m.Add("arch_frames", "stone_trim",
          Transformed(Extrusion(ArchFrameOutline(opening_w, spring, band, 16), 0.0, 0.25), at));
  };
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 0.0 : width;
    const Vector3d normal(0.0, side == 0 ? 1.0 : -1.0, 0.0);
    for (size_t i = 0; i + 1 < layout.pillar_x.size(); ++i) {
      const double xc = (layout.pillar_x[i] + layout.pillar_x[i + 1]) / 2;
      const Eigen::Affine3d frame = WallFrame(Vector3d(xc, y, 0.0), normal);
      add_arch(frame, 6.0, 8.0, 11.5, "glass", 0.6);
      // Doorways only in some bays (the same ones on both walls, so the hall keeps its
      // symmetry); the other bays have blind arches where machines and phones can stand.
      const bool doorway = layout.doorway_bays.count(static_cast<int>(i)) > 0;
      add_arch(frame, 3.6, 4.2, 0.0, doorway ? "doorway" : "blind_arch", 0.45);
      if (doorway) {
        m.Add("doors", "door_bronze", Transformed(BoxSpan(-1.7, 1.7, 0.0, 3.2, 0.04, 0.10), frame));
      }
    }
  }
  // End walls: one great arched window over three doorways, as in a classic concourse.
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 0.0 : length;
    const Vector3d normal(side == 0 ? 1.0 : -1.0, 0.0, 0.0);
    const Eigen::Affine3d frame = WallFrame(Vector3d(x, width / 2, 0.0), normal);
    add_arch(frame, 18.0, 4.5, 10.5, "glass", 0.8);
    for (double u : {-8.0, 0.0, 8.0}) {
      const Eigen::Affine3d door = frame * Eigen::Translation3d(u, 0, 0);
      add_arch(door, 4.0, 5.0, 0.0, "doorway", 0.5);
      m.Add("doors", "door_bronze", Transformed(BoxSpan(-1.9, 1.9, 0.0, 3.6, 0.04, 0.10), door));
    }
  }
  return m;
}

// An engaged pillar (pilaster) of the hall: 1.6 m wide, projecting 1.0 m, from the floor to
// the cornice, with base and capital. Origin at the foot of its back (the wall face), front
// facing +x (into the hall).
AssetMesh Pillar() {
  AssetMesh m("pillar");
  m.Material("stone", Vector3d::Ones(), "stone.png");
  m.Material("stone_trim", Rgb(228, 214, 186));
  m.Add("shaft", "stone", BoxSpan(0.0, 1.0, -0.8, 0.8, 0.0, 24.5, {2.0}));
  m.Add("base", "stone_trim", BoxSpan(0.0, 1.3, -1.0, 1.0, 0.0, 1.2));
  m.Add("base", "stone_trim", BoxSpan(0.0, 1.18, -0.92, 0.92, 1.2, 1.5));
  m.Add("capital", "stone_trim", BoxSpan(0.0, 1.35, -1.05, 1.05, 23.0, 24.5));
  // Fluting: three shallow vertical ribs give the shaft a column-like light/shadow rhythm.
  for (double y : {-0.45, 0.0, 0.45}) {
    m.Add("flutes", "stone_trim", BoxSpan(1.0, 1.06, y - 0.09, y + 0.09, 1.5, 23.0));
  }
  return m;
}

// Classic double-sided station clock on a wall bracket. Origin at the mounting point on the
// wall, at the height of the dial centre; the bracket reaches out along +x and the two dials
// face +y and -y (along the wall), so people walking along the hall see it from both ways.
// Dial diameter 1.0 m.
AssetMesh StationClock() {
  AssetMesh m("clock");
  m.Material("bracket", Rgb(36, 38, 40));
  m.Material("case", Rgb(40, 40, 42));
  m.Material("dial", Vector3d::Ones(), "station_clock_face.png");
  const double reach = 0.78, radius = 0.5, half_depth = 0.08;
  m.Add("bracket", "bracket", BoxSpan(0.0, 0.04, -0.12, 0.12, -0.2, 0.9));
  m.Add("bracket", "bracket", BoxSpan(0.0, reach + 0.1, -0.03, 0.03, 0.66, 0.74));
  // Diagonal strut from the plate up to the arm.
  m.Add("bracket", "bracket", Rod(Vector3d(0.02, 0, 0.05), Vector3d(0.5, 0, 0.68), 0.02, 8));
  m.Add("bracket", "bracket", Rod(Vector3d(reach, 0, 0.48), Vector3d(reach, 0, 0.68), 0.025, 10));
  // Case: a drum about the y axis with rounded rims.
  const Geometry drum = Lathe({{0, -half_depth},
                               {radius - 0.03, -half_depth},
                               {radius, -half_depth + 0.03},
                               {radius, half_depth - 0.03},
                               {radius - 0.03, half_depth},
                               {0, half_depth}},
                              48);
  Eigen::Affine3d case_pose = Eigen::Affine3d::Identity();
  case_pose.translate(Vector3d(reach, 0, 0));
  case_pose.rotate(Eigen::AngleAxisd(-kPi / 2, Vector3d::UnitX()));  // z (drum axis) -> +y.
  m.Add("case", "case", Transformed(drum, case_pose));
  const Geometry dial = Disc(radius - 0.035, 48);
  m.Add("dial_front", "dial",
        Transformed(dial, Pose(Vector3d(reach, half_depth + 0.001, 0), kPi / 2)), false);
  m.Add("dial_back", "dial",
        Transformed(dial, Pose(Vector3d(reach, -half_depth - 0.001, 0), -kPi / 2)), false);
  return m;
}

// Round steel litter bin, 0.52 m across and 0.9 m tall, with a colour-coded band, labels
// front and back and a dark opening under a rolled rim. Origin at the base centre.
AssetMesh Trashcan() {
  AssetMesh m("trashcan");
  m.Material("body", Vector3d::Ones(), "trashcan.png");
  m.Material("rim", Rgb(70, 72, 76));
  m.Material("opening", Rgb(12, 12, 12));
  m.Material("foot", Rgb(30, 30, 32));
  // v = 0 at the floor .. 1 at the top of the side, so the label band lands on the side only.
  const Geometry body = Lathe({{0, 0.04}, {0.24, 0.04}, {0.25, 0.06}, {0.25, 0.87}, {0, 0.87}}, 40,
                              false, {0.0, 0.0, 0.0, 1.0, 1.0});
  // Turn so the labels (u = 0.25, 0.75 of the texture) face +x and -x.
  m.Add("body", "body", Transformed(body, Pose(Vector3d::Zero(), -kPi / 2)));
  m.Add("rim", "rim",
        Lathe({{0.215, 0.86}, {0.262, 0.86}, {0.262, 0.9}, {0.215, 0.9}, {0.215, 0.86}}, 40));
  m.Add("opening", "opening",
        Transformed(Disc(0.216, 40), Pose(Vector3d(0, 0, 0.871), 0, -kPi / 2)), false);
  m.Add("foot", "foot", Cylinder(0.2, 0.0, 0.04, 24));
  return m;
}

// Pedestal payphone with a coloured acoustic hood and a lit TELEPHONE sign, as found along
// station walls. Origin at the base centre, back against a wall at x = -0.3, front +x.
AssetMesh Payphone() {
  AssetMesh m("payphone");
  m.Material("hood", Rgb(20, 70, 160));
  m.Material("steel", Rgb(150, 154, 160));
  m.Material("panel", Vector3d::Ones(), "payphone_panel.png");
  m.Material("sign", Vector3d::Ones(), "payphone_sign.png", Vector3d(0.25, 0.25, 0.25));
  m.Material("handset", Rgb(20, 20, 22));
  m.Add("post", "steel", BoxSpan(-0.3, -0.16, -0.08, 0.08, 0.0, 1.0));
  m.Add("post", "steel", BoxSpan(-0.3, 0.05, -0.2, 0.2, 0.0, 0.03));
  // Hood: back, two sloped sides, roof, sign.
  m.Add("hood", "hood", BoxSpan(-0.3, -0.26, -0.42, 0.42, 0.95, 2.1));
  for (double s : {-1.0, 1.0}) {
    const std::vector<Vector2d> side = {{-0.3, 0.95}, {0.05, 0.95}, {0.22, 2.1}, {-0.3, 2.1}};
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translate(Vector3d(0, s * 0.4, 0));
    t.rotate(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitX()));  // outline (x, z) -> world (x, z).
    m.Add("hood", "hood", Transformed(Extrusion(side, -0.02, 0.02), t));
  }
  m.Add("hood", "hood", BoxSpan(-0.3, 0.24, -0.44, 0.44, 2.1, 2.16));
  m.Add("sign_box", "hood", BoxSpan(-0.22, 0.18, -0.4, 0.4, 2.16, 2.42));
  m.Add("sign", "sign",
        Quad(Vector3d(0.181, -0.38, 2.18), Vector3d(0.181, 0.38, 2.18), Vector3d(0.181, 0.38, 2.40),
             Vector3d(0.181, -0.38, 2.40)),
        false);
  // Phone body with its front panel decal.
  m.Add("body", "steel", BoxSpan(-0.26, -0.12, -0.17, 0.17, 1.0, 1.62));
  m.Add("panel", "panel",
        Quad(Vector3d(-0.119, -0.16, 1.02), Vector3d(-0.119, 0.16, 1.02),
             Vector3d(-0.119, 0.16, 1.6), Vector3d(-0.119, -0.16, 1.6)),
        false);
  m.Add("shelf", "steel", BoxSpan(-0.26, 0.08, -0.38, 0.38, 0.94, 0.98));
  // Handset in its cradle on the left of the body (-y seen from the front), with its cord.
  m.Add("handset", "handset", BoxSpan(-0.15, -0.09, -0.235, -0.185, 1.22, 1.46));
  m.Add("handset", "handset", BoxSpan(-0.16, -0.07, -0.245, -0.175, 1.44, 1.5));
  m.Add("handset", "handset", BoxSpan(-0.16, -0.07, -0.245, -0.175, 1.17, 1.23));
  m.Add("handset", "handset",
        Rod(Vector3d(-0.12, -0.21, 1.17), Vector3d(-0.13, -0.16, 1.05), 0.008, 6));
  return m;
}

// Self-service ticket machine: 0.8 m wide, 0.6 m deep, 1.85 m tall, red brand stripe, touch
// screen with a blue UI (lit), card reader, coin slot, ticket tray. Origin at the base centre,
// front +x.
AssetMesh TicketMachine() {
  AssetMesh m("ticket_machine");
  m.Material("body", Rgb(196, 200, 204));
  m.Material("brand", Rgb(196, 28, 36));
  m.Material("plinth", Rgb(50, 52, 56));
  m.Material("front", Vector3d::Ones(), "ticket_machine_front.png");
  m.Material("screen", Vector3d::Ones(), "ticket_machine_front.png", Vector3d(0.35, 0.35, 0.4));
  m.Add("plinth", "plinth", BoxSpan(-0.3, 0.28, -0.4, 0.4, 0.0, 0.08));
  m.Add("body", "body", BoxSpan(-0.3, 0.22, -0.4, 0.4, 0.08, 1.74));
  m.Add("hood", "brand", BoxSpan(-0.3, 0.3, -0.42, 0.42, 1.74, 1.86));
  m.Add("ledge", "body", BoxSpan(0.22, 0.31, -0.36, 0.36, 0.86, 0.92));
  const double x = 0.2205, y0 = -0.38, y1 = 0.38, z0 = 0.1, z1 = 1.72;
  m.Add("front", "front",
        Quad(Vector3d(x, y0, z0), Vector3d(x, y1, z0), Vector3d(x, y1, z1), Vector3d(x, y0, z1)),
        false);
  // The screen is the texture's pixel rectangle (26..230) x (84..244) of 256 x 512, drawn again
  // a millimetre proud with an emissive material so it glows like a display.
  auto u = [&](double px) { return px / 256.0; };
  auto v = [&](double py) { return 1.0 - py / 512.0; };
  auto yz = [&](double px, double py) {
    return Vector3d(x + 0.001, y0 + (y1 - y0) * u(px), z0 + (z1 - z0) * v(py));
  };
  m.Add("screen", "screen",
        Quad(yz(26, 244), yz(230, 244), yz(230, 84), yz(26, 84),
             {Vector2d(u(26), v(244)), Vector2d(u(230), v(244)), Vector2d(u(230), v(84)),
              Vector2d(u(26), v(84))}),
        false);
  return m;
}

// Long double-sided wooden waiting bench (3 m) with a central backrest, as in big American
// concourses. Origin at the base centre, length along y.
AssetMesh Bench() {
  AssetMesh m("bench");
  m.Material("wood", Vector3d::Ones(), "wood.png");
  m.Material("iron", Rgb(40, 40, 42));
  m.Add("seat", "wood", BoxSpan(-0.55, 0.55, -1.5, 1.5, 0.42, 0.47));
  m.Add("back", "wood", BoxSpan(-0.04, 0.04, -1.5, 1.5, 0.47, 1.05));
  m.Add("back", "wood", BoxSpan(-0.07, 0.07, -1.52, 1.52, 1.05, 1.1));
  for (double y : {-1.45, 0.0, 1.45}) {
    m.Add("frame", "iron", BoxSpan(-0.5, 0.5, y - 0.04, y + 0.04, 0.0, 0.42));
    m.Add("frame", "iron", BoxSpan(-0.06, 0.06, y - 0.05, y + 0.05, 0.0, 1.08));
  }
  return m;
}

// Newsstand / café kiosk: 3 m x 2 m, 2.7 m tall, sign band and shelves of goods on all sides
// (texture variants NEWS, CAFE, FLOWERS), a counter and a flat roof. Origin at the base centre.
AssetMesh Kiosk() {
  AssetMesh m("kiosk");
  m.Material("walls", Vector3d::Ones(), "kiosk.png");
  m.Material("counter", Rgb(150, 110, 70));
  m.Material("roof", Rgb(50, 52, 56));
  m.Add("walls", "walls", BoxSpan(-1.0, 1.0, -1.5, 1.5, 0.0, 2.5));
  m.Add("counter", "counter", BoxSpan(-1.2, 1.2, -1.7, 1.7, 0.95, 1.02));
  m.Add("roof", "roof", BoxSpan(-1.25, 1.25, -1.75, 1.75, 2.5, 2.7));
  return m;
}

// Framed advertising poster 1.2 m x 1.8 m (five texture variants). Origin at the bottom centre
// of its back (the mounting point on a wall), face +x.
AssetMesh Poster() {
  AssetMesh m("poster");
  m.Material("frame", Rgb(30, 30, 32));
  m.Material("print", Vector3d::Ones(), "poster.png", Vector3d(0.15, 0.15, 0.15));
  m.Add("frame", "frame", BoxSpan(0.0, 0.05, -0.65, 0.65, 0.0, 1.9));
  m.Add("print", "print",
        Quad(Vector3d(0.051, -0.6, 0.05), Vector3d(0.051, 0.6, 0.05), Vector3d(0.051, 0.6, 1.85),
             Vector3d(0.051, -0.6, 1.85)),
        false);
  return m;
}

// Hanging split-flap departure board 8 m x 2.5 m. Origin at the mounting point (back, bottom
// centre), face +x.
AssetMesh DepartureBoard() {
  AssetMesh m("departure_board");
  m.Material("frame", Rgb(24, 24, 26));
  m.Material("board", Vector3d::Ones(), "departure_board.png", Vector3d(0.3, 0.3, 0.3));
  m.Add("frame", "frame", BoxSpan(0.0, 0.4, -4.1, 4.1, 0.0, 2.6));
  m.Add("board", "board",
        Quad(Vector3d(0.401, -3.95, 0.1), Vector3d(0.401, 3.95, 0.1), Vector3d(0.401, 3.95, 2.5),
             Vector3d(0.401, -3.95, 2.5)),
        false);
  return m;
}

// Small enclosed information booth (6 m x 4 m x 3.2 m) with a doorway in its +x wall and a
// glazed counter window in its -x wall high enough that a camera at 1.6 m sees only the
// ceiling inside. Origin at the base centre. Used to hide a landmark from most viewpoints.
AssetMesh InfoBooth() {
  AssetMesh m("info_booth");
  m.Material("panel", Vector3d::Ones(), "wood.png");
  m.Material("roof", Rgb(60, 44, 30));
  m.Material("sign", Rgb(20, 60, 140));
  const double hx = 3.0, hy = 2.0, h = 3.2, t = 0.15;
  m.Add("walls", "panel", BoxSpan(-hx, hx, -hy, -hy + t, 0.0, h, {2.0}));
  m.Add("walls", "panel", BoxSpan(-hx, hx, hy - t, hy, 0.0, h, {2.0}));
  m.Add("walls", "panel", BoxSpan(-hx, -hx + t, -hy + t, hy - t, 0.0, h, {2.0}));
  // Front wall with a 1.2 m doorway near its -y end.
  m.Add("walls", "panel", BoxSpan(hx - t, hx, -hy + t, -1.6, 0.0, h, {2.0}));
  m.Add("walls", "panel", BoxSpan(hx - t, hx, -0.4, hy - t, 0.0, h, {2.0}));
  m.Add("walls", "panel", BoxSpan(hx - t, hx, -1.6, -0.4, 2.3, h, {2.0}));
  m.Add("roof", "roof", BoxSpan(-hx - 0.2, hx + 0.2, -hy - 0.2, hy + 0.2, h, h + 0.25));
  m.Add("sign", "sign", BoxSpan(-1.5, 1.5, -0.1, 0.1, h + 0.25, h + 1.0));
  return m;
}

// A standing person, 1.72 m, simple but person-shaped: shoes, legs, torso, arms, neck, head
// and hair, coloured from the person.png atlas (six clothing variants). Origin between the
// feet, facing +x.
AssetMesh Person() {
  AssetMesh m("person");
  m.Material("clothes", Vector3d::Ones(), "person.png");
  m.Material("shoes", Rgb(30, 26, 24));
  // Atlas regions (u0, v0, u1, v1); v up, so the image's top half is v in [0.5, 1].
  auto skin = [](const Geometry& g) { return RemapUv(g, 0.05, 0.55, 0.45, 0.95); };
  auto hair = [](const Geometry& g) { return RemapUv(g, 0.55, 0.55, 0.95, 0.95); };
  auto top = [](const Geometry& g) { return RemapUv(g, 0.05, 0.05, 0.45, 0.45); };
  auto bottom = [](const Geometry& g) { return RemapUv(g, 0.55, 0.05, 0.95, 0.45); };
  for (double s : {-1.0, 1.0}) {
    m.Add("shoes", "shoes", BoxSpan(-0.06, 0.17, s * 0.1 - 0.05, s * 0.1 + 0.05, 0.0, 0.07));
    // Legs taper from hip to ankle.
    m.Add(
        "legs", "clothes",
        bottom(Transformed(Lathe({{0, 0}, {0.055, 0}, {0.075, 0.5}, {0.085, 0.86}, {0, 0.86}}, 10),
                           Pose(Vector3d(0.0, s * 0.1, 0.06)))));
    // Arms hang slightly away from the body.
    m.Add("arms", "clothes",
          top(Rod(Vector3d(0.0, s * 0.235, 1.43), Vector3d(0.02, s * 0.27, 0.88), 0.045, 8)));
    m.Add("hands", "clothes",
          skin(Transformed(Sphere(0.05, 8, 5), Pose(Vector3d(0.02, s * 0.27, 0.84)))));
  }
  // Torso: a lofted, slightly tapered block from hips to shoulders.
  auto ring = [](double z, double hx, double hy) {
    return std::vector<Vector3d>{{-hx, -hy, z}, {hx, -hy, z}, {hx, hy, z}, {-hx, hy, z}};
  };
  m.Add("torso", "clothes",
        top(Loft({ring(0.86, 0.11, 0.18), ring(1.2, 0.12, 0.19), ring(1.44, 0.11, 0.23),
                  ring(1.48, 0.08, 0.16)})));
  m.Add("neck", "clothes", skin(Cylinder(0.045, 1.47, 1.55, 8)));
  m.Add("head", "clothes", skin(Transformed(Sphere(0.1, 14, 8), Pose(Vector3d(0, 0, 1.63)))));
  // Hair: a cap over the back and top of the head.
  m.Add("hair", "clothes",
        hair(Transformed(Sphere(0.102, 14, 8), Pose(Vector3d(-0.035, 0, 1.665)))));
  return m;
}

// Great bronze chandelier of a classic concourse: a bowl with a ring of glowing globes, hung
// 8 m below its ceiling mount on a rod. Origin at the mounting point (top), hanging along -z.
AssetMesh Chandelier() {
  AssetMesh m("chandelier");
  m.Material("bronze", Rgb(120, 90, 50));
  m.Material("glow", Rgb(255, 240, 200), "", Vector3d(0.7, 0.65, 0.5));
  const double top = -8.0;
  m.Add("rod", "bronze", Rod(Vector3d(0, 0, top), Vector3d(0, 0, 0), 0.06, 8));
  m.Add("bowl", "bronze",
        Lathe({{0, top - 2.0},
               {0.35, top - 2.0},
               {1.3, top - 1.3},
               {1.7, top - 1.0},
               {1.7, top - 0.9},
               {0.4, top - 0.5},
               {0.12, top},
               {0, top}},
              24));
  m.Add("finial", "glow", Transformed(Sphere(0.3, 12, 6), Pose(Vector3d(0, 0, top - 2.2))));
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * kPi * k / 12;
    const Vector3d c(1.95 * std::cos(a), 1.95 * std::sin(a), top - 0.7);
    m.Add("globes", "glow", Transformed(Sphere(0.2, 8, 5), Pose(c)));
    m.Add("arms", "bronze",
          Rod(Vector3d(1.6 * std::cos(a), 1.6 * std::sin(a), top - 0.95), c - Vector3d(0, 0, 0.18),
              0.03, 6));
  }
  return m;
}

}  // namespace

StationLayout DefaultStationLayout() { return StationLayout{}; }

void AddStationAssets(AssetSet& assets) {
  const StationLayout layout = DefaultStationLayout();
  assets.meshes.push_back(Hall(layout));
  assets.meshes.push_back(Pillar());
  assets.meshes.push_back(StationClock());
  assets.meshes.push_back(Trashcan());
  assets.meshes.push_back(Payphone());
  assets.meshes.push_back(TicketMachine());
  assets.meshes.push_back(Bench());
  assets.meshes.push_back(Kiosk());
  assets.meshes.push_back(Poster());
  assets.meshes.push_back(DepartureBoard());
  assets.meshes.push_back(InfoBooth());
  assets.meshes.push_back(Person());
  assets.meshes.push_back(Chandelier());
}

}  // namespace semloc::scenes::generator
