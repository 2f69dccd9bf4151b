#pragma once
// Synthetic records for the spectral tests: linear deep-water wave components seen by a buoy
// or a vessel held at a heading (no speed), built from the derivation in docs/spectral.md.
#include <cmath>
#include <string>
#include <vector>

#include "wavedir/core/angles.hpp"
#include "wavedir/spectral/doppler.hpp"

namespace wavedir::spectral::test {

struct Component {
  double f_hz, from_deg, amplitude_m, phase_rad;
};

// Rows (time, disp_up, disp_north, disp_east) of a heave-displacement buoy. At the buoy the
// component is eta = A cos(eps - w t); the orbit's displacement along the propagation (towards
// from + 180) is -A sin(eps - w t).
inline std::vector<std::vector<double>> buoy_rows(const std::vector<Component>& components, double rate_hz, double duration_s) {
  std::vector<std::vector<double>> rows;
  for (long i = 0; i < static_cast<long>(duration_s * rate_hz); ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    double z = 0, n = 0, e = 0;
    for (const auto& c : components) {
      const double phase = c.phase_rad - 2.0 * kPi * c.f_hz * t;
      const double towards = deg_to_rad(c.from_deg + 180.0);
      const double along = -c.amplitude_m * std::sin(phase);
      z += c.amplitude_m * std::cos(phase);
      n += along * std::cos(towards);
      e += along * std::sin(towards);
    }
    rows.push_back({t, z, n, e});
  }
  return rows;
}
inline const std::vector<std::string> kBuoyColumns = {"time", "disp_up", "disp_north", "disp_east"};

// Rows of a vessel log (time, heave_accel, heave_motion, pitch, roll, yaw, north_vel,
// east_vel) for a hull that follows the surface at heading `heading_deg`, not moving: the
// slope along the propagation is -A k sin(eps - w t), pitch = slope along the bow, roll =
// -(slope towards starboard), heave (down) = -eta, heave_accel (down) = w^2 eta.
inline std::vector<std::vector<double>> vessel_rows(const std::vector<Component>& components, double heading_deg, double rate_hz,
                                                    double duration_s) {
  std::vector<std::vector<double>> rows;
  const double psi = deg_to_rad(heading_deg);
  for (long i = 0; i < static_cast<long>(duration_s * rate_hz); ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    double eta = 0, accel = 0, sn = 0, se = 0;
    for (const auto& c : components) {
      const double w = 2.0 * kPi * c.f_hz, k = w * w / kGravity;
      const double phase = c.phase_rad - w * t;
      const double towards = deg_to_rad(c.from_deg + 180.0);
      const double slope = -c.amplitude_m * k * std::sin(phase);
      eta += c.amplitude_m * std::cos(phase);
      accel += w * w * c.amplitude_m * std::cos(phase);
      sn += slope * std::cos(towards);
      se += slope * std::sin(towards);
    }
    const double along = sn * std::cos(psi) + se * std::sin(psi);
    const double starboard = -sn * std::sin(psi) + se * std::cos(psi);
    rows.push_back({t, accel, -eta, along, -starboard, wrap_pi(psi), 0.0, 0.0});
  }
  return rows;
}
inline const std::vector<std::string> kVesselColumns = {"time", "heave_accel", "heave_motion", "pitch", "roll", "yaw", "north_vel", "east_vel"};

}  // namespace wavedir::spectral::test
