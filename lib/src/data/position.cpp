#include "wavedir/data/position.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::data {

NorthEast offset_from_fix(double lat0_deg, double lon0_deg, double lat_deg, double lon_deg) {
  constexpr double kEarthRadiusM = 6371008.8;  // mean radius
  return {kEarthRadiusM * deg_to_rad(lat_deg - lat0_deg),
          kEarthRadiusM * std::cos(deg_to_rad(lat0_deg)) * deg_to_rad(wrap180(lon_deg - lon0_deg))};
}

}  // namespace wavedir::data
