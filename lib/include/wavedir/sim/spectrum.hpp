#pragma once
// The sea's energy distribution: the JONSWAP frequency spectrum and the cos^(2s) directional
// spreading of Longuet-Higgins et al. (1963).
#include <vector>

#include "wavedir/core/rng.hpp"

namespace wavedir::sim {

// JONSWAP spectral density S(f) in m^2/Hz for significant height hs_m and peak period tp_s,
// with peak enhancement gamma (1: Pierson-Moskowitz) and the usual widths sigma = 0.07 below
// and 0.09 above the peak. Scaled by the Goda (1988) alpha so that 4 sqrt(m0) ~ hs (within a
// few percent); sea_state normalizes its components exactly.
double jonswap_density(double f_hz, double hs_m, double tp_s, double gamma);

// D(theta) proportional to cos^(2s)((theta - mean) / 2) on (-pi, pi] around the mean.
// Its first circular moment is s / (s + 1), so sigma_1 = sqrt(2 (1 - s/(s+1))) = sqrt(2/(s+1)).
class DirectionalSpreading {
 public:
  DirectionalSpreading(double mean_dir_rad, double s);
  double mean() const { return mean_; }
  double s() const { return s_; }
  double density(double theta_rad) const;  // normalized: integrates to 1 over a full turn
  // Inverse of the cumulative distribution: u in [0, 1) -> direction (rad), unwrapped around
  // the mean (mean - pi, mean + pi).
  double quantile(double u) const;
  double sample(Rng& rng) const { return quantile(rng.uniform()); }

 private:
  double mean_, s_;
  std::vector<double> cdf_;  // cumulative on a uniform grid of offsets in [-pi, pi]
  double norm_ = 1.0;
};

}  // namespace wavedir::sim
