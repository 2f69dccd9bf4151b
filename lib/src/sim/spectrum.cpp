#include "wavedir/sim/spectrum.hpp"

#include <algorithm>
#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::sim {

double jonswap_density(double f, double hs, double tp, double gamma) {
  if (!(f > 0.0)) return 0.0;
  const double fp = 1.0 / tp;
  const double sigma = f <= fp ? 0.07 : 0.09;
  const double r = std::exp(-(f - fp) * (f - fp) / (2.0 * sigma * sigma * fp * fp));
  // Goda's fit of the scale for a given Hs and gamma.
  const double beta = 0.0624 / (0.230 + 0.0336 * gamma - 0.185 / (1.9 + gamma)) * (1.094 - 0.01915 * std::log(gamma));
  return beta * hs * hs * std::pow(tp, -4.0) * std::pow(f, -5.0) * std::exp(-1.25 * std::pow(fp / f, 4.0)) *
         std::pow(gamma, r);
}

namespace {
constexpr int kGrid = 4096;  // CDF table resolution: 0.09 deg steps, far below any spread of interest

double unnormalized(double offset, double s) { return std::pow(std::abs(std::cos(0.5 * offset)), 2.0 * s); }
}  // namespace

DirectionalSpreading::DirectionalSpreading(double mean_dir_rad, double s) : mean_(mean_dir_rad), s_(s) {
  cdf_.assign(kGrid + 1, 0.0);
  const double h = 2.0 * kPi / kGrid;
  for (int i = 1; i <= kGrid; ++i) {  // trapezoid rule
    const double x0 = -kPi + (i - 1) * h, x1 = -kPi + i * h;
    cdf_[i] = cdf_[i - 1] + 0.5 * h * (unnormalized(x0, s) + unnormalized(x1, s));
  }
  norm_ = cdf_.back();
  for (auto& c : cdf_) c /= norm_;
}

double DirectionalSpreading::density(double theta) const {
  return unnormalized(wrap_pi(theta - mean_), s_) / norm_;
}

double DirectionalSpreading::quantile(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  const int i = std::clamp(static_cast<int>(it - cdf_.begin()), 1, kGrid);
  const double c0 = cdf_[i - 1], c1 = cdf_[i];
  const double frac = c1 > c0 ? (u - c0) / (c1 - c0) : 0.5;
  const double h = 2.0 * kPi / kGrid;
  return mean_ + (-kPi + (i - 1 + frac) * h);
}

}  // namespace wavedir::sim
