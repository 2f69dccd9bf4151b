#include "wavedir/sim/hull.hpp"

#include <cmath>
#include <cstdlib>

namespace wavedir::sim {
namespace {

// Station j of n sits at x = m_j * h with m_j = 2 j - (n - 1) (odd or even integers) and
// h = half the spacing, so cos(alpha x_j) = T_|m_j|(cos(alpha h)) by the Chebyshev recurrence.
double station_half_step(const HullGeometry& g) {
  return g.stations > 1 ? 0.5 * g.waterline_fraction * g.length_m / (g.stations - 1) : 0.0;
}

}  // namespace

std::vector<HullPoint> hull_points(const HullGeometry& g) {
  std::vector<HullPoint> pts;
  const double h = station_half_step(g);
  for (double side : {-0.5, 0.5}) {
    for (int j = 0; j < g.stations; ++j) pts.push_back({(2 * j - (g.stations - 1)) * h, side * g.hull_separation_m});
  }
  return pts;
}

HullForcing hull_forcing(const WaveField& field, const HullGeometry& g, double north, double east, double yaw,
                         double t) {
  HullForcing f;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double h = station_half_step(g);
  const double y0 = 0.5 * g.hull_separation_m;
  const int n = g.stations;
  double cheb[64];  // T_0..T_{n-1}; stations are limited to 63 by the config
  for (const auto& c : field.components()) {
    // k_vec along the body axes: e_x = (cos yaw, sin yaw), e_y = (-sin yaw, cos yaw) in NED.
    const double alpha = c.kn * cy + c.ke * sy;
    const double beta = -c.kn * sy + c.ke * cy;
    double gx = 1.0;
    if (n > 1) {
      const double c1 = std::cos(alpha * h);
      cheb[0] = 1.0;
      cheb[1] = c1;
      for (int m = 2; m < n; ++m) cheb[m] = 2.0 * c1 * cheb[m - 1] - cheb[m - 2];
      double s = 0.0;
      for (int j = 0; j < n; ++j) s += cheb[std::abs(2 * j - (n - 1))];
      gx = s / n;
    }
    const double gain = c.amplitude * gx * std::cos(beta * y0);
    const double psi = c.omega * t - (c.kn * north + c.ke * east) + c.phase;
    const double cs = std::cos(psi), sn = std::sin(psi);
    f.eta += gain * cs;
    f.slope_x += gain * sn * alpha;
    f.slope_y += gain * sn * beta;
    const double u = gain * c.velocity_factor * cs / c.k;  // speed along k_vec / k, times k below
    f.vel_n += u * c.kn;
    f.vel_e += u * c.ke;
    // Transverse velocity u * beta varies along x as d cos(psi)/dx = alpha sin(psi).
    f.dvy_dx += gain * c.velocity_factor * sn * alpha * beta / c.k;
  }
  return f;
}

}  // namespace wavedir::sim
