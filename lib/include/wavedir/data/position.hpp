#pragma once
// Positions for the track figure (never a feature): the offset of a fix from a reference fix.

namespace wavedir::data {

struct NorthEast {
  double north_m, east_m;
};

// North and east metres of the fix (lat_deg, lon_deg) from the fix (lat0_deg, lon0_deg) on a
// local flat earth of the mean earth radius (6371008.8 m): metres of error over a few
// kilometres, which a track figure cannot show. The longitude difference is wrapped to
// (-180, 180], so a track across the antimeridian stays continuous.
NorthEast offset_from_fix(double lat0_deg, double lon0_deg, double lat_deg, double lon_deg);

}  // namespace wavedir::data
