#pragma once

#include <cstdint>
#include <set>
#include <vector>

#include "scenes/generator/asset.h"

namespace semloc::scenes::generator {

// The seed of the one generator that draws all texture noise. Changing it changes every
// texture, so the committed assets and the reproduction test would have to be regenerated.
inline constexpr std::uint64_t kAssetSeed = 20240611;

// Dimensions of the station hall that the hall mesh and station.yaml share (seed 000, Sec. V:
// 88 m x 41 m, 29 m high). Pillars stand on both long walls at pillar_x (0 and length are the
// corners, which have no pillar of their own).
struct StationLayout {
  double length = 88.0;  // x, metres.
  double width = 41.0;   // y, metres.
  double height = 29.0;  // metres.
  std::vector<double> pillar_x = {0, 11, 22, 33, 44, 55, 66, 77, 88};
  // Bays (between pillar_x[i] and pillar_x[i + 1]) whose ground-level arch is a doorway on
  // both long walls; the others are blind arches. Symmetric (i <-> 7 - i) like the hall.
  std::set<int> doorway_bays = {1, 3, 4, 6};
};

StationLayout DefaultStationLayout();

// Appends the station meshes (hall, pillar, clock, trashcan, payphone, ticket_machine, bench,
// kiosk, poster, departure_board, info_booth, person, chandelier) to `assets`.
void AddStationAssets(AssetSet& assets);

// Appends the office meshes (office_room, door, door_handle, bookshelf, pc_table, air_cleaner,
// wash_stand, printer, desk, chair, mug, cup, monitor, wall_clock, ski_boot, whiteboard).
void AddOfficeAssets(AssetSet& assets);

// Every shipped asset: meshes of both scenes and all textures, drawn with a generator seeded
// with `seed`. Deterministic: equal seeds give equal bytes once written.
AssetSet BuildAssetSet(std::uint64_t seed = kAssetSeed);

}  // namespace semloc::scenes::generator
