#pragma once

#include <string>
#include <vector>

namespace semloc {

// How likely one class is at each bearing around the robot. Bin i of N covers
// [-pi + 2*pi*i/N, -pi + 2*pi*(i+1)/N) and is centred at -pi + 2*pi*(i + 0.5)/N (docs/design.md).
// Invariant: values.size() == N >= 1, every value in [0, 1].
struct BearingHeatmap {
  int class_id = 0;  // 1-based, as in ObjectMap.
  std::vector<double> values;

  BearingHeatmap() = default;
  BearingHeatmap(int class_id_in, int num_bins) : class_id(class_id_in), values(num_bins, 0.0) {}

  int num_bins() const { return static_cast<int>(values.size()); }
  double BearingOfBin(int bin) const;      // radians, bin centre.
  int BinOfBearing(double bearing) const;  // any finite radians -> [0, N).
  std::string Validate() const;
};

}  // namespace semloc
