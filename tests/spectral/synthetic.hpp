#pragma once
// Synthetic records for the spectral tests: linear deep-water wave components seen by a buoy
// or a vessel held at a heading (no speed), built from the derivation in docs/spectral.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "wavedir/core/angles.hpp"
#include "wavedir/spectral/doppler.hpp"

namespace wavedir::spectral::test {

struct Component {
  double f_hz, from_deg, amplitude_m, phase_rad;
};

// A small deterministic generator, so the seas are the same everywhere.
struct SplitMix {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
  }
};

// A spread sea of n components: frequencies spread evenly (jittered) over [f_low, f_high],
// amplitudes sqrt(shape(f)) x amplitude_scale, each direction a quantile of
// D(theta) ~ cos^(2s)((theta - mean_from) / 2), the quantiles shuffled over the frequencies, so
// that the sea's first-moment m1 is s / (s + 1) at every frequency band wide enough.
template <class Shape>
std::vector<Component> cos2s_sea(double f_low, double f_high, Shape shape, double amplitude_scale, double s, double mean_from_deg,
                                 int n, std::uint64_t seed) {
  std::vector<double> cdf(3601);
  double sum = 0.0;
  for (int i = 0; i <= 3600; ++i) {
    const double theta = deg_to_rad(-180.0 + 0.1 * i);
    sum += std::pow(std::cos(theta / 2.0), 2.0 * s);
    cdf[static_cast<std::size_t>(i)] = sum;
  }
  for (auto& v : cdf) v /= sum;
  SplitMix rng{seed};
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  for (int i = n - 1; i > 0; --i) std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(rng.uniform() * (i + 1))]);
  std::vector<Component> sea;
  for (int i = 0; i < n; ++i) {
    const double q = (order[static_cast<std::size_t>(i)] + 0.5) / n;
    const auto at = std::lower_bound(cdf.begin(), cdf.end(), q) - cdf.begin();
    const double f = f_low + (f_high - f_low) * (i + rng.uniform()) / n;
    sea.push_back({f, mean_from_deg - 180.0 + 0.1 * static_cast<double>(at), amplitude_scale * std::sqrt(shape(f)), 2 * kPi * rng.uniform()});
  }
  return sea;
}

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

// A straight leg of a vessel's run: its heading and how long it is held.
struct Leg {
  double heading_deg, duration_s;
};

// Rows of a vessel log (time, heave_accel, heave_motion, pitch, roll, yaw, north_vel,
// east_vel) for a hull that follows the surface, moving at `speed_mps` from the origin along
// `legs` one after the other (speed 0: held at each heading). At the hull's position r(t) the
// component is eta = A cos(eps - w t + k p.r), p the propagation (towards from + 180), so on a
// leg of heading h the hull feels it at the encounter frequency w_e = w - k U p.h; the slope
// along the propagation is -A k sin(...), pitch = slope along the bow, roll = -(slope towards
// starboard), heave (down) = -eta, heave_accel (down) = w_e^2 eta (the second time derivative
// along the leg; the turns between legs are instant).
inline std::vector<std::vector<double>> vessel_leg_rows(const std::vector<Component>& components, const std::vector<Leg>& legs,
                                                        double rate_hz, double speed_mps = 0.0) {
  std::vector<std::vector<double>> rows;
  double r_north = 0.0, r_east = 0.0, leg_start = 0.0;
  long i = 0;
  for (const Leg& leg : legs) {
    const double psi = deg_to_rad(leg.heading_deg);
    const double hn = std::cos(psi), he = std::sin(psi);
    const double leg_end = leg_start + leg.duration_s;
    for (;; ++i) {
      const double t = static_cast<double>(i) / rate_hz;
      if (t >= leg_end - 1e-9) break;
      const double rn = r_north + speed_mps * (t - leg_start) * hn, re = r_east + speed_mps * (t - leg_start) * he;
      double eta = 0, accel = 0, sn = 0, se = 0;
      for (const auto& c : components) {
        const double w = 2.0 * kPi * c.f_hz, k = w * w / kGravity;
        const double towards = deg_to_rad(c.from_deg + 180.0);
        const double pn = std::cos(towards), pe = std::sin(towards);
        const double we = w - k * speed_mps * (pn * hn + pe * he);
        const double phase = c.phase_rad - w * t + k * (pn * rn + pe * re);
        const double slope = -c.amplitude_m * k * std::sin(phase);
        eta += c.amplitude_m * std::cos(phase);
        accel += we * we * c.amplitude_m * std::cos(phase);
        sn += slope * pn;
        se += slope * pe;
      }
      const double along = sn * hn + se * he;
      const double starboard = -sn * he + se * hn;
      rows.push_back({t, accel, -eta, along, -starboard, wrap_pi(psi), speed_mps * hn, speed_mps * he});
    }
    r_north += speed_mps * leg.duration_s * hn;
    r_east += speed_mps * leg.duration_s * he;
    leg_start = leg_end;
  }
  return rows;
}

// One leg: a hull at heading `heading_deg` for `duration_s`.
inline std::vector<std::vector<double>> vessel_rows(const std::vector<Component>& components, double heading_deg, double rate_hz,
                                                    double duration_s, double speed_mps = 0.0) {
  return vessel_leg_rows(components, {{heading_deg, duration_s}}, rate_hz, speed_mps);
}
inline const std::vector<std::string> kVesselColumns = {"time", "heave_accel", "heave_motion", "pitch", "roll", "yaw", "north_vel", "east_vel"};

}  // namespace wavedir::spectral::test
