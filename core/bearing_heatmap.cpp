#include "core/bearing_heatmap.h"

#include <cmath>
#include <sstream>

#include "core/angles.h"

namespace semloc {

double BearingHeatmap::BearingOfBin(int bin) const {
  return -kPi + kTwoPi * (bin + 0.5) / num_bins();
}

int BearingHeatmap::BinOfBearing(double bearing) const {
  const int n = num_bins();
  int bin = static_cast<int>(std::floor((WrapAngle(bearing) + kPi) / kTwoPi * n));
  if (bin >= n) bin -= n;
  if (bin < 0) bin += n;
  return bin;
}

std::string BearingHeatmap::Validate() const {
  std::ostringstream out;
  if (values.empty()) out << "BearingHeatmap.values is empty: must have >= 1 bin\n";
  for (size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= 0.0 && values[i] <= 1.0)) {
      out << "BearingHeatmap.values[" << i << "] = " << values[i] << ": must be in [0, 1]\n";
      break;
    }
  }
  return out.str();
}

}  // namespace semloc
