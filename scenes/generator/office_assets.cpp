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

// A front-facing (+x) textured decal rectangle at depth x spanning y0..y1, z0..z1.
Geometry FrontDecal(double x, double y0, double y1, double z0, double z1) {
  return Quad(Vector3d(x, y0, z0), Vector3d(x, y1, z0), Vector3d(x, y1, z1), Vector3d(x, y0, z1));
}

// The 10 m x 10 m laboratory of seed 001 (3 m high). Origin at the south-west floor corner,
// floor [0, 10] x [0, 10]. Three windows in the north wall, a door frame in the west wall at
// y = 1.05..1.95 (the door leaf is door.obj, its handle the door_handle class), ceiling lights.
AssetMesh OfficeRoom() {
  AssetMesh m("office_room");
  m.Material("plaster", Rgb(226, 224, 214));
  m.Material("skirting", Rgb(90, 92, 96));
  m.Material("carpet", Vector3d::Ones(), "carpet.png");
  // The ceiling glows a little: it faces away from the sun but is lit by the ceiling lights.
  m.Material("ceiling", Vector3d::Ones(), "ceiling_tiles.png", Vector3d(0.2, 0.2, 0.2));
  m.Material("glass", Vector3d::Ones(), "window.png", Vector3d(0.55, 0.6, 0.66));
  m.Material("frame", Rgb(200, 202, 204));
  m.Material("light", Rgb(250, 250, 245), "", Vector3d(0.6, 0.6, 0.58));
  m.Material("door_frame", Rgb(120, 90, 60));
  const double s = 10.0, h = 3.0, t = 0.2;
  m.Add("floor", "carpet", BoxSpan(-t, s + t, -t, s + t, -0.1, 0.0, {1.0}));
  m.Add("ceiling", "ceiling", BoxSpan(-t, s + t, -t, s + t, h, h + 0.1, {1.2}));
  m.Add("walls", "plaster", BoxSpan(-t, s + t, -t, 0.0, 0.0, h));
  m.Add("walls", "plaster", BoxSpan(-t, s + t, s, s + t, 0.0, h));
  m.Add("walls", "plaster", BoxSpan(-t, 0.0, 0.0, s, 0.0, h));
  m.Add("walls", "plaster", BoxSpan(s, s + t, 0.0, s, 0.0, h));
  for (double k : {0.0, s - 0.012}) {
    m.Add("skirting", "skirting", BoxSpan(0.0, s, k, k + 0.012, 0.0, 0.08));
    m.Add("skirting", "skirting", BoxSpan(k, k + 0.012, 0.012, s - 0.012, 0.0, 0.08));
  }
  // Windows in the north wall: glazing 2 cm proud of the wall with a frame around it.
  for (double x : {2.5, 5.0, 7.5}) {
    const double w = 1.8, z0 = 0.9, z1 = 2.4;
    m.Add("windows", "glass",
          Quad(Vector3d(x + w / 2, s - 0.02, z0), Vector3d(x - w / 2, s - 0.02, z0),
               Vector3d(x - w / 2, s - 0.02, z1), Vector3d(x + w / 2, s - 0.02, z1)),
          false);
    m.Add("window_frames", "frame",
          BoxSpan(x - w / 2 - 0.06, x + w / 2 + 0.06, s - 0.2, s, z0 - 0.06, z0));
    m.Add("window_frames", "frame",
          BoxSpan(x - w / 2 - 0.06, x + w / 2 + 0.06, s - 0.06, s, z1, z1 + 0.06));
    m.Add("window_frames", "frame", BoxSpan(x - w / 2 - 0.06, x - w / 2, s - 0.06, s, z0, z1));
    m.Add("window_frames", "frame", BoxSpan(x + w / 2, x + w / 2 + 0.06, s - 0.06, s, z0, z1));
  }
  // Door casing around the door leaf's place in the west wall.
  m.Add("door_frame", "door_frame", BoxSpan(0.0, 0.03, 0.95, 1.05, 0.0, 2.15));
  m.Add("door_frame", "door_frame", BoxSpan(0.0, 0.03, 1.95, 2.05, 0.0, 2.15));
  m.Add("door_frame", "door_frame", BoxSpan(0.0, 0.03, 0.95, 2.05, 2.05, 2.15));
  for (double x : {3.0, 7.0}) {
    for (double y : {3.0, 7.0}) {
      m.Add("lights", "light", BoxSpan(x - 0.6, x + 0.6, y - 0.3, y + 0.3, h - 0.03, h));
    }
  }
  return m;
}

// Wooden office door leaf, 0.9 m x 2.05 m x 4 cm, closed in its frame. Origin at the bottom
// centre of its back (the wall face), face +x. Its handle is the separate door_handle mesh,
// mounted at (0.04, 0.35, 1.0) in this frame.
AssetMesh Door() {
  AssetMesh m("door");
  m.Material("leaf", Vector3d::Ones(), "door.png");
  m.Add("leaf", "leaf", BoxSpan(0.0, 0.04, -0.45, 0.45, 0.0, 2.05));
  return m;
}

// Lever door handle on a round rose, as on office doors: 0.13 m lever pointing to -y, 6 cm
// off the door. Origin at the mounting point (centre of the rose on the door face), +x out.
AssetMesh DoorHandle() {
  AssetMesh m("door_handle");
  m.Material("steel", Rgb(190, 192, 196));
  m.Material("dark", Rgb(60, 62, 66));
  m.Add("rose", "steel",
        Transformed(Lathe({{0, 0}, {0.027, 0}, {0.027, 0.006}, {0.02, 0.012}, {0, 0.012}}, 20),
                    // Lathe axis z -> +x.
                    Eigen::Affine3d(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()))));
  m.Add("spindle", "steel", Rod(Vector3d(0.01, 0, 0), Vector3d(0.06, 0, 0), 0.009, 10));
  m.Add("lever", "steel", BoxSpan(0.05, 0.068, -0.13, 0.008, -0.009, 0.009));
  m.Add("escutcheon", "steel", BoxSpan(0.0, 0.004, -0.012, 0.012, -0.085, -0.045));
  m.Add("keyhole", "dark", BoxSpan(0.004, 0.005, -0.004, 0.004, -0.075, -0.055));
  return m;
}

// Bookcase 1.0 m wide, 0.35 m deep, 1.9 m tall with five shelves of books (spine texture with
// two variants). Origin at the base centre, back against a wall at x = -0.175, open front +x.
AssetMesh Bookshelf() {
  AssetMesh m("bookshelf");
  // Only the books are textured: `texture_variant` swaps every texture of a mesh, and the
  // spines are the part that has variants.
  m.Material("wood", Rgb(170, 128, 84));
  m.Material("books", Vector3d::Ones(), "book_spines.png");
  const double d0 = -0.175, d1 = 0.175, hw = 0.5, h = 1.9, t = 0.02;
  m.Add("carcass", "wood", BoxSpan(d0, d1, -hw, -hw + t, 0.0, h));
  m.Add("carcass", "wood", BoxSpan(d0, d1, hw - t, hw, 0.0, h));
  m.Add("carcass", "wood", BoxSpan(d0, d0 + 0.01, -hw + t, hw - t, 0.0, h));
  m.Add("carcass", "wood", BoxSpan(d0, d1, -hw + t, hw - t, 0.0, 0.08));
  m.Add("carcass", "wood", BoxSpan(d0, d1, -hw + t, hw - t, h - t, h));
  const int shelves = 5;
  const double pitch = (h - 0.08 - t) / shelves;
  for (int i = 0; i < shelves; ++i) {
    const double z = 0.08 + i * pitch;
    if (i > 0) m.Add("shelves", "wood", BoxSpan(d0 + 0.01, d1, -hw + t, hw - t, z - t, z));
    // Books fill the compartment, set back from the shelf edge; every other row ends short so
    // the rows do not look stamped.
    const double right = (i % 2) ? hw - t - 0.12 : hw - t;
    m.Add("books", "books",
          RemapUv(BoxSpan(d0 + 0.03, d1 - 0.03, -hw + t, right, z, z + pitch - 0.05), 0.0, 0.0,
                  (right + hw - t) / (2 * (hw - t)), 1.0));
  }
  return m;
}

// Desk-height table (1.2 m x 0.7 m x 0.72 m) carrying a PC tower, a monitor, a keyboard and
// a mouse: the "PC table" of seed 001. Origin at the base centre, the user sits at +x and the
// screen faces +x.
AssetMesh PcTable() {
  AssetMesh m("pc_table");
  m.Material("top", Vector3d::Ones(), "desk_wood.png");
  m.Material("metal", Rgb(70, 72, 76));
  m.Material("case", Rgb(36, 38, 42));
  m.Material("pc_front", Vector3d::Ones(), "pc_front.png");
  m.Material("screen", Vector3d::Ones(), "monitor_screen.png", Vector3d(0.4, 0.4, 0.45));
  m.Material("keys", Rgb(220, 222, 224));
  const double h = 0.72;
  m.Add("top", "top", BoxSpan(-0.35, 0.35, -0.6, 0.6, h - 0.03, h));
  for (double x : {-0.31, 0.31}) {
    for (double y : {-0.56, 0.56})
      m.Add("legs", "metal", BoxSpan(x - 0.025, x + 0.025, y - 0.025, y + 0.025, 0.0, h - 0.03));
  }
  // PC tower at the +y end of the table top, beside the monitor.
  m.Add("tower", "case", BoxSpan(-0.25, 0.2, 0.36, 0.54, h, h + 0.42));
  m.Add("tower_front", "pc_front", FrontDecal(0.201, 0.365, 0.535, h + 0.01, h + 0.41), false);
  // Monitor: base, neck, 0.55 m x 0.34 m screen.
  m.Add("monitor", "case", BoxSpan(-0.2, -0.04, -0.12, 0.12, h, h + 0.015));
  m.Add("monitor", "case", BoxSpan(-0.16, -0.13, -0.03, 0.03, h, h + 0.2));
  m.Add("monitor", "case", BoxSpan(-0.13, -0.09, -0.29, 0.29, h + 0.12, h + 0.48));
  m.Add("screen", "screen", FrontDecal(-0.089, -0.275, 0.275, h + 0.135, h + 0.465), false);
  m.Add("keyboard", "keys", BoxSpan(0.05, 0.2, -0.22, 0.22, h, h + 0.02));
  m.Add("keyboard", "case", BoxSpan(0.08, 0.14, -0.34, -0.28, h, h + 0.03));
  return m;
}

// Floor-standing air cleaner: 0.3 m deep, 0.42 m wide, 1.1 m tall, white with a front grille
// and a control strip, dark top outlet. Origin at the base centre, front +x.
AssetMesh AirCleaner() {
  AssetMesh m("air_cleaner");
  m.Material("shell", Rgb(240, 242, 242));
  m.Material("front", Vector3d::Ones(), "air_cleaner_front.png");
  m.Material("outlet", Rgb(80, 84, 88));
  m.Add("shell", "shell",
        Transformed(BeveledPanel(Vector3d(0.3, 0.42, 1.1), 0.03), Pose(Vector3d(-0.15, 0, 0))));
  m.Add("front", "front", FrontDecal(0.1505, -0.18, 0.18, 0.06, 1.04), false);
  m.Add("outlet", "outlet", BoxSpan(-0.1, 0.08, -0.15, 0.15, 1.1, 1.11));
  return m;
}

// Wash stand: white basin on a vanity cabinet, chrome tap, splash-back and a mirror above.
// 0.6 m wide, 0.5 m deep; mirror up to 1.85 m. Origin at the base centre, back against a wall
// at x = -0.25, front +x.
AssetMesh WashStand() {
  AssetMesh m("wash_stand");
  m.Material("cabinet", Rgb(236, 236, 232));
  m.Material("door_line", Rgb(150, 150, 150));
  m.Material("ceramic", Rgb(250, 250, 250));
  m.Material("basin", Rgb(200, 210, 214));
  m.Material("chrome", Rgb(210, 214, 220));
  m.Material("mirror", Rgb(170, 190, 200), "", Vector3d(0.15, 0.17, 0.19));
  m.Material("tile", Rgb(200, 220, 226));
  m.Add("cabinet", "cabinet", BoxSpan(-0.25, 0.2, -0.3, 0.3, 0.08, 0.78));
  m.Add("plinth", "door_line", BoxSpan(-0.25, 0.17, -0.28, 0.28, 0.0, 0.08));
  m.Add("door_line", "door_line", BoxSpan(0.2, 0.205, -0.004, 0.004, 0.12, 0.74));
  m.Add("door_line", "chrome", BoxSpan(0.2, 0.22, -0.05, -0.03, 0.6, 0.7));
  m.Add("door_line", "chrome", BoxSpan(0.2, 0.22, 0.03, 0.05, 0.6, 0.7));
  // Counter with the basin: a white slab and a grey oval recess decal.
  m.Add("counter", "ceramic", BoxSpan(-0.25, 0.25, -0.31, 0.31, 0.78, 0.86));
  Geometry bowl = Transformed(Disc(0.17, 32), Pose(Vector3d(0.03, 0, 0.8605), 0, -kPi / 2));
  for (auto& v : bowl.vertices) v.position.x() = 0.03 + (v.position.x() - 0.03) * 0.75;
  m.Add("basin", "basin", bowl, false);
  m.Add("tap", "chrome", Rod(Vector3d(-0.19, 0, 0.86), Vector3d(-0.19, 0, 1.0), 0.014, 10));
  m.Add("tap", "chrome", Rod(Vector3d(-0.19, 0, 0.99), Vector3d(-0.08, 0, 0.99), 0.011, 10));
  m.Add("tap", "chrome", BoxSpan(-0.21, -0.17, -0.06, 0.06, 1.02, 1.04));
  m.Add("splash", "tile", BoxSpan(-0.25, -0.235, -0.31, 0.31, 0.86, 1.12));
  m.Add("mirror_frame", "chrome", BoxSpan(-0.25, -0.23, -0.3, 0.3, 1.2, 1.85));
  m.Add("mirror", "mirror", FrontDecal(-0.2295, -0.28, 0.28, 1.22, 1.83), false);
  return m;
}

// Office laser printer (0.42 m wide, 0.45 m deep, 0.36 m tall, light grey with output tray,
// control panel and two paper trays) on a matching 0.5 m cabinet. Origin at the base centre,
// front +x.
AssetMesh Printer() {
  AssetMesh m("printer");
  m.Material("cabinet", Rgb(96, 98, 104));
  m.Material("body", Rgb(214, 214, 210));
  m.Material("front", Vector3d::Ones(), "printer_front.png");
  m.Material("tray", Rgb(60, 62, 66));
  m.Material("paper", Rgb(250, 250, 250));
  m.Add("cabinet", "cabinet", BoxSpan(-0.25, 0.25, -0.25, 0.25, 0.0, 0.5));
  const double z = 0.5;
  m.Add("body", "body", BoxSpan(-0.225, 0.2, -0.21, 0.21, z, z + 0.36));
  m.Add("front", "front", FrontDecal(0.2005, -0.2, 0.2, z + 0.01, z + 0.35), false);
  // Sloped output tray recessed in the top, with a printed sheet in it.
  m.Add("output", "tray", BoxSpan(-0.15, 0.12, -0.16, 0.16, z + 0.36, z + 0.365));
  m.Add("output", "paper", BoxSpan(-0.12, 0.1, -0.105, 0.105, z + 0.365, z + 0.368));
  return m;
}

// Plain office desk 1.4 m x 0.7 m x 0.74 m with a drawer pedestal. Origin at the base centre,
// user at -x.
AssetMesh Desk() {
  AssetMesh m("desk");
  m.Material("top", Vector3d::Ones(), "desk_wood.png");
  m.Material("frame", Rgb(170, 172, 176));
  m.Material("handles", Rgb(60, 62, 66));
  const double h = 0.74;
  m.Add("top", "top", BoxSpan(-0.35, 0.35, -0.7, 0.7, h - 0.03, h));
  m.Add("frame", "frame", BoxSpan(-0.33, 0.33, -0.7, -0.66, 0.0, h - 0.03));
  m.Add("frame", "frame", BoxSpan(0.3, 0.34, -0.66, 0.66, 0.3, h - 0.03));  // Modesty panel.
  m.Add("pedestal", "frame", BoxSpan(-0.33, 0.3, 0.26, 0.7, 0.0, h - 0.03));
  for (double z : {0.2, 0.42, 0.62})
    m.Add("handles", "handles", BoxSpan(-0.345, -0.33, 0.42, 0.54, z, z + 0.02));
  return m;
}

// Swivel office chair: five-star base on castors, gas lift, seat and backrest. Origin at the
// base centre, the sitter faces +x.
AssetMesh Chair() {
  AssetMesh m("chair");
  m.Material("plastic", Rgb(30, 30, 32));
  m.Material("fabric", Rgb(40, 60, 110));
  m.Material("chrome", Rgb(170, 174, 180));
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * kPi * k / 5;
    const Vector3d tip(0.3 * std::cos(a), 0.3 * std::sin(a), 0.06);
    m.Add("base", "plastic", Rod(Vector3d(0, 0, 0.08), tip, 0.02, 6));
    m.Add("castors", "plastic",
          Transformed(Sphere(0.03, 8, 4), Pose(Vector3d(tip.x(), tip.y(), 0.03))));
  }
  m.Add("lift", "chrome", Cylinder(0.025, 0.08, 0.44, 12));
  m.Add("seat", "fabric",
        Transformed(BeveledPanel(Vector3d(0.08, 0.48, 0.46), 0.02),
                    // Pitch -90: the panel's beveled +x face turns up, its height runs to -x.
                    Pose(Vector3d(0.23, 0, 0.44), 0, -kPi / 2)));
  m.Add("back_post", "plastic", BoxSpan(-0.27, -0.24, -0.03, 0.03, 0.44, 0.72));
  m.Add("back", "fabric", BoxSpan(-0.3, -0.24, -0.22, 0.22, 0.62, 1.08));
  return m;
}

// Coffee mug, 8.2 cm across and 9.5 cm tall, with a handle at -y and coffee inside; label
// texture with two variants. Origin at the base centre.
AssetMesh Mug() {
  AssetMesh m("mug");
  m.Material("glaze", Vector3d::Ones(), "mug.png");
  m.Material("coffee", Rgb(50, 30, 18));
  const double r = 0.041, h = 0.095;
  m.Add("body", "glaze",
        Transformed(Lathe({{0, 0}, {r - 0.003, 0}, {r, 0.004}, {r, h}, {0, h}}, 28, false,
                          {0.0, 0.0, 0.0, 1.0, 1.0}),
                    Pose(Vector3d::Zero(), -kPi / 2)));
  m.Add("coffee", "coffee",
        Transformed(Disc(r - 0.005, 28), Pose(Vector3d(0, 0, h + 0.0005), 0, -kPi / 2)), false);
  // Handle: a D-shaped loop of short rods in the y-z plane.
  std::vector<Vector3d> loop;
  for (int i = 0; i <= 8; ++i) {
    const double a = -kPi / 2 + kPi * i / 8;
    loop.emplace_back(0.0, -(r + 0.02 * std::cos(a)) + 0.004, h / 2 + 0.03 * std::sin(a));
  }
  for (size_t i = 0; i + 1 < loop.size(); ++i)
    m.Add("handle", "glaze", Rod(loop[i], loop[i + 1], 0.006, 6));
  return m;
}

// Disposable coffee cup (8 cm rim, 11 cm tall) with a brown sleeve and a white lid.
// Origin at the base centre.
AssetMesh Cup() {
  AssetMesh m("cup");
  m.Material("paper", Vector3d::Ones(), "cup.png");
  m.Material("lid", Rgb(246, 246, 244));
  m.Add("body", "paper",
        Transformed(
            Lathe({{0, 0}, {0.028, 0}, {0.04, 0.11}, {0, 0.11}}, 28, false, {0.0, 0.0, 1.0, 1.0}),
            Pose(Vector3d::Zero(), -kPi / 2)));
  m.Add("lid", "lid",
        Lathe({{0, 0.108}, {0.043, 0.108}, {0.043, 0.118}, {0.034, 0.125}, {0, 0.125}}, 28));
  return m;
}

// Flat-panel monitor (0.55 m x 0.34 m screen, lit) on a stand, as on the desks. Origin at the
// base centre, screen facing +x.
AssetMesh Monitor() {
  AssetMesh m("monitor");
  m.Material("case", Rgb(36, 38, 42));
  m.Material("screen", Vector3d::Ones(), "monitor_screen.png", Vector3d(0.4, 0.4, 0.45));
  m.Add("base", "case", BoxSpan(-0.1, 0.08, -0.12, 0.12, 0.0, 0.015));
  m.Add("neck", "case", BoxSpan(-0.06, -0.03, -0.03, 0.03, 0.0, 0.2));
  m.Add("panel", "case", BoxSpan(-0.03, 0.01, -0.29, 0.29, 0.12, 0.48));
  m.Add("screen", "screen", FrontDecal(0.0105, -0.275, 0.275, 0.135, 0.465), false);
  return m;
}

// Round office wall clock, 0.3 m across and 5 cm deep, numbered dial. Origin at the mounting
// point (centre of its back on the wall), dial facing +x.
AssetMesh WallClock() {
  AssetMesh m("wall_clock");
  m.Material("rim", Rgb(24, 24, 26));
  m.Material("dial", Vector3d::Ones(), "wall_clock_face.png");
  m.Add("case", "rim",
        Transformed(Lathe({{0, 0}, {0.15, 0}, {0.15, 0.045}, {0.135, 0.05}, {0, 0.05}}, 40),
                    Eigen::Affine3d(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()))));
  m.Add("dial", "dial", Transformed(Disc(0.134, 40), Pose(Vector3d(0.0505, 0, 0))), false);
  return m;
}

// Alpine ski boot, 0.32 m long and 0.33 m tall: hard shell (red), black sole, cuff and four
// buckles. Origin at the base centre, toe +x.
AssetMesh SkiBoot() {
  AssetMesh m("ski_boot");
  m.Material("shell", Rgb(200, 30, 36));
  m.Material("sole", Rgb(24, 24, 26));
  m.Material("cuff", Rgb(30, 30, 34));
  m.Material("buckle", Rgb(190, 194, 200));
  m.Add("sole", "sole", BoxSpan(-0.16, 0.16, -0.05, 0.05, 0.0, 0.03));
  // Shell: lofted cross-sections from the toe box up the instep.
  auto ring = [](double x0, double x1, double hw, double z) {
    return std::vector<Vector3d>{{x0, -hw, z}, {x1, -hw, z}, {x1, hw, z}, {x0, hw, z}};
  };
  m.Add("shell", "shell",
        Loft({ring(-0.15, 0.15, 0.05, 0.03), ring(-0.15, 0.14, 0.055, 0.08),
              ring(-0.14, 0.06, 0.055, 0.13), ring(-0.12, 0.0, 0.05, 0.2)}));
  m.Add("cuff", "cuff", Loft({ring(-0.12, 0.0, 0.05, 0.19), ring(-0.125, 0.02, 0.052, 0.33)}));
  for (double z : {0.1, 0.15, 0.23, 0.29}) {
    const double x = z < 0.2 ? 0.06 - (z - 0.1) * 0.8 : 0.005 + (z - 0.2) * 0.1;
    m.Add("buckles", "buckle", BoxSpan(x - 0.03, x + 0.005, -0.062, 0.062, z, z + 0.012));
  }
  return m;
}

// Wall-mounted whiteboard 1.8 m x 1.0 m. Origin at the mounting point (bottom centre of its
// back), face +x.
AssetMesh Whiteboard() {
  AssetMesh m("whiteboard");
  m.Material("frame", Rgb(170, 174, 178));
  m.Material("board", Vector3d::Ones(), "whiteboard.png");
  m.Add("frame", "frame", BoxSpan(0.0, 0.03, -0.9, 0.9, 0.0, 1.0));
  m.Add("board", "board", FrontDecal(0.0305, -0.89, 0.89, 0.01, 0.99), false);
  m.Add("tray", "frame", BoxSpan(0.0, 0.07, -0.4, 0.4, -0.02, 0.0));
  return m;
}

// Seed 002's distractors: objects of a mug's or cup's size and shape that are neither. A
// cereal bowl (15 cm across, 6 cm tall), origin at the base centre.
AssetMesh Bowl() {
  AssetMesh m("bowl");
  m.Material("glaze", Rgb(214, 206, 188));
  m.Add("body", "glaze",
        Lathe({{0, 0},
               {0.035, 0},
               {0.05, 0.02},
               {0.072, 0.055},
               {0.075, 0.06},
               {0.069, 0.06},
               {0.045, 0.026},
               {0.03, 0.008},
               {0, 0.008}},
              32, true));
  return m;
}

// A plastic drinks bottle (7 cm across, 23 cm tall) with a darker cap, origin at the base centre.
AssetMesh Bottle() {
  AssetMesh m("bottle");
  m.Material("plastic", Rgb(70, 140, 180));
  m.Material("cap", Rgb(30, 60, 120));
  m.Add("body", "plastic",
        Lathe({{0, 0},
               {0.032, 0},
               {0.035, 0.006},
               {0.035, 0.15},
               {0.03, 0.18},
               {0.015, 0.205},
               {0.013, 0.215},
               {0, 0.215}},
              24, true));
  m.Add("cap", "cap", Cylinder(0.015, 0.215, 0.232, 16));
  return m;
}

// A small cardboard box (20 x 15 x 12 cm) with a strip of tape, origin at the base centre.
AssetMesh SmallBox() {
  AssetMesh m("small_box");
  m.Material("cardboard", Rgb(176, 138, 92));
  m.Material("tape", Rgb(200, 180, 130));
  m.Add("box", "cardboard", BoxSpan(-0.1, 0.1, -0.075, 0.075, 0.0, 0.12));
  m.Add("tape", "tape", BoxSpan(-0.101, 0.101, -0.02, 0.02, 0.118, 0.1205));
  return m;
}

}  // namespace

void AddOfficeAssets(AssetSet& assets) {
  assets.meshes.push_back(OfficeRoom());
  assets.meshes.push_back(Door());
  assets.meshes.push_back(DoorHandle());
  assets.meshes.push_back(Bookshelf());
  assets.meshes.push_back(PcTable());
  assets.meshes.push_back(AirCleaner());
  assets.meshes.push_back(WashStand());
  assets.meshes.push_back(Printer());
  assets.meshes.push_back(Desk());
  assets.meshes.push_back(Chair());
  assets.meshes.push_back(Mug());
  assets.meshes.push_back(Cup());
  assets.meshes.push_back(Monitor());
  assets.meshes.push_back(WallClock());
  assets.meshes.push_back(SkiBoot());
  assets.meshes.push_back(Whiteboard());
  assets.meshes.push_back(Bowl());
  assets.meshes.push_back(Bottle());
  assets.meshes.push_back(SmallBox());
}

}  // namespace semloc::scenes::generator
