#include "wavedir/spectral/window_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wavedir/core/error.hpp"
#include "wavedir/spectral/moments.hpp"

namespace wavedir::spectral {

namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace

WindowFeatures::WindowFeatures(std::vector<double> band_edges_hz, double rate_hz, int samples, const std::string& key,
                               const std::string& window_key)
    : edges_(std::move(band_edges_hz)), rate_hz_(rate_hz), samples_(samples), welch_(std::max(8, samples), rate_hz) {
  if (edges_.size() < 2) throw ConfigError(key + ": at least two band edges are needed");
  for (std::size_t i = 0; i < edges_.size(); ++i)
    if (!(edges_[i] > 0.0) || (i > 0 && !(edges_[i] > edges_[i - 1])))
      throw ConfigError(key + ": the band edges must be positive and ascending (Hz)");
  const double duration_s = samples / rate_hz;
  // Two periods of the lowest band: fewer and its lowest waves are not resolved.
  if (duration_s < 2.0 / edges_.front() || samples < 8)
    throw ConfigError(key + ": the window (" + window_key + ", " + number(duration_s) + " s of input rows) is shorter than two periods of the lowest band edge " +
                      number(edges_.front()) + " Hz (" + number(2.0 / edges_.front()) + " s): lengthen the window or raise the lowest edge");
  if (edges_.back() > 0.5 * rate_hz * (1.0 + 1e-9))
    throw ConfigError(key + ": the highest band edge " + number(edges_.back()) + " Hz is above the windows' Nyquist frequency " +
                      number(0.5 * rate_hz) + " Hz");
  const double df = rate_hz / samples;
  for (std::size_t b = 0; b + 1 < edges_.size(); ++b) {
    // Bins k df with low <= k df < high.
    const long first = static_cast<long>(std::ceil(edges_[b] / df - 1e-9));
    const long last = static_cast<long>(std::ceil(edges_[b + 1] / df - 1e-9)) - 1;
    if (last < std::max(1L, first))
      throw ConfigError(key + ": the band [" + number(edges_[b]) + ", " + number(edges_[b + 1]) + ") Hz holds no frequency of a " +
                        number(duration_s) + " s window (its bins are " + number(df) + " Hz apart): widen the band or lengthen the window");
    band_bins_hz_.emplace_back(std::max(1L, first) * df, last * df);
  }
}

std::vector<std::string> WindowFeatures::names() const {
  std::vector<std::string> out;
  for (int b = 0; b < bands(); ++b)
    for (const char* m : {"energy_share", "a1", "b1", "a2", "b2"}) out.push_back("band" + std::to_string(b) + "_" + m);
  for (const char* g : {"peak_hz", "log10_heave_var_m2", "speed_mps", "first_order_cos", "first_order_sin"}) out.emplace_back(g);
  return out;
}

void WindowFeatures::compute(const double* z, const double* along, const double* across, double speed_mps, double* out) {
  welch_.add(z, along, across);
  welch_.take_result(spectra_);
  const double df = spectra_.df_hz();
  const double low = band_bins_hz_.front().first, high = band_bins_hz_.back().second;
  double total = 0.0;  // the heave variance over the bands, m^2
  for (std::size_t k = 0; k < spectra_.s.size(); ++k)
    if (spectra_.freq_hz[k] >= low - 1e-9 && spectra_.freq_hz[k] <= high + 1e-9) total += spectra_.s[k](0, 0).real() * df;
  std::fill(out, out + size(), 0.0);
  for (int b = 0; b < bands(); ++b) {
    const auto [first_hz, last_hz] = band_bins_hz_[static_cast<std::size_t>(b)];
    double energy = 0.0;
    for (std::size_t k = 0; k < spectra_.s.size(); ++k)
      if (spectra_.freq_hz[k] >= first_hz - 1e-9 && spectra_.freq_hz[k] <= last_hz + 1e-9) energy += spectra_.s[k](0, 0).real();
    if (!(energy > 0.0) || !(total > 0.0)) continue;  // a flat band: zeros
    const BandEstimate e = estimate_band(spectra_, first_hz, last_hz);
    double* o = out + 5 * b;
    o[0] = e.energy / total;
    o[1] = e.a1;
    o[2] = e.b1;
    o[3] = e.a2;
    o[4] = e.b2;
  }
  double* g = out + 5 * bands();
  g[2] = speed_mps;
  g[1] = std::log10(std::max(total, 1e-12));
  if (!(total > 0.0)) return;
  g[0] = peak_frequency_hz(spectra_, low, high);
  const BandEstimate all = estimate_band(spectra_, low, high);
  const double m1 = std::hypot(all.a1, all.b1);
  if (m1 > 0.0) {
    g[3] = all.a1 / m1;
    g[4] = all.b1 / m1;
  }
}

}  // namespace wavedir::spectral
