#include "wavedir/spectral/doppler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wavedir/core/angles.hpp"

namespace wavedir::spectral {

double encounter_hz(double f_hz, double a_mps) {
  const double w = 2.0 * kPi * f_hz;
  return (w - w * w * a_mps / kGravity) / (2.0 * kPi);
}

std::optional<double> wave_hz(double fe_hz, double a_mps) {
  const double we = 2.0 * kPi * fe_hz;
  if (std::abs(a_mps) < 1e-9) return fe_hz;
  // a w^2 / g - w + we = 0 (following, a > 0) or |a| w^2 / g + w - we = 0 (head, a < 0).
  const double c = 4.0 * std::abs(a_mps) * we / kGravity;
  double w;
  if (a_mps < 0) {
    w = (std::sqrt(1.0 + c) - 1.0) * kGravity / (2.0 * -a_mps);
  } else {
    if (c > 1.0) return std::nullopt;
    // The smaller root, written without cancellation: 2 we / (1 + sqrt(1 - c)).
    w = 2.0 * we / (1.0 + std::sqrt(1.0 - c));
  }
  return w / (2.0 * kPi);
}

double turning_wave_hz(double a_mps) {
  if (a_mps <= 0) return std::numeric_limits<double>::infinity();
  return kGravity / (4.0 * kPi * a_mps);
}

DopplerCheck doppler_check(double fe_peak_hz, double a_mps, double min_hz, double max_hz, double factor) {
  DopplerCheck check;
  check.wave_peak_hz = wave_hz(fe_peak_hz, a_mps);
  if (a_mps <= 0) return check;
  const double f_star = turning_wave_hz(a_mps);
  if (!check.wave_peak_hz || f_star < factor * *check.wave_peak_hz) check.hazards.push_back("doppler_fold");
  if (2.0 * f_star < max_hz) check.hazards.push_back("doppler_reversed");
  if (check.wave_peak_hz) {
    // The lower half of the band in log frequency: below f_p / sqrt(factor) a peaked sea holds
    // little energy (flagging from f_p / factor blanked windows on the sea scenario whose error
    // was that of the unflagged ones, docs/spectral.md "Flags").
    const double low_edge = std::max(*check.wave_peak_hz / std::sqrt(factor), min_hz);
    if (encounter_hz(low_edge, a_mps) < min_hz) check.hazards.push_back("doppler_hidden");
  }
  return check;
}

}  // namespace wavedir::spectral
