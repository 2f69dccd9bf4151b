#include "wavedir/spectral/moments.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"

namespace wavedir::spectral {

Moments moments_at(const Matrix3c& s) {
  Moments m;
  const double zz = s(0, 0).real(), nn = s(1, 1).real(), ee = s(2, 2).real();
  const double horizontal = nn + ee;
  if (!(zz > 0) || !(horizontal > 0)) return m;
  const double norm = std::sqrt(zz * horizontal);
  m.a1 = s(0, 1).imag() / norm;
  m.b1 = s(0, 2).imag() / norm;
  m.a2 = (nn - ee) / horizontal;
  m.b2 = 2.0 * s(1, 2).real() / horizontal;
  m.coherence = std::min(1.0, (std::norm(s(0, 1)) + std::norm(s(0, 2))) / (zz * horizontal));
  return m;
}

double direction_from_deg(double a1, double b1) { return wrap360(rad_to_deg(std::atan2(b1, a1))); }

double first_moment_spread_deg(double a1, double b1) {
  const double m1 = std::min(1.0, std::hypot(a1, b1));
  return rad_to_deg(std::sqrt(2.0 * (1.0 - m1)));
}

namespace {

bool in_band(double f, double low, double high) { return f >= low - 1e-12 && f <= high + 1e-12; }

}  // namespace

double peak_frequency_hz(const CrossSpectra& spectra, double low_hz, double high_hz) {
  double best = -1.0, f_best = 0.0;
  for (std::size_t k = 0; k < spectra.s.size(); ++k) {
    if (!in_band(spectra.freq_hz[k], low_hz, high_hz)) continue;
    if (spectra.s[k](0, 0).real() > best) {
      best = spectra.s[k](0, 0).real();
      f_best = spectra.freq_hz[k];
    }
  }
  if (best < 0) throw DataError("no spectral bin lies in [" + std::to_string(low_hz) + ", " + std::to_string(high_hz) + "] Hz");
  return f_best;
}

namespace {

// Sums of the cross-spectra over bins, from which the band's moments are formed.
struct BinSums {
  double zz = 0.0, quad_n = 0.0, quad_e = 0.0, norm = 0.0, nn_minus_ee = 0.0, ne = 0.0, horizontal = 0.0;
  double coherence = 0.0;  // S_zz-weighted
  int bins = 0;
  void add(const Matrix3c& s) {
    const double e = s(0, 0).real(), h = s(1, 1).real() + s(2, 2).real();
    zz += e;
    quad_n += s(0, 1).imag();
    quad_e += s(0, 2).imag();
    norm += std::sqrt(std::max(0.0, e) * std::max(0.0, h));
    nn_minus_ee += s(1, 1).real() - s(2, 2).real();
    ne += s(1, 2).real();
    horizontal += h;
    coherence += e * moments_at(s).coherence;
    ++bins;
  }
  // The first moments of the sums: the quad-spectra summed over the bins, normalized by the
  // sum of the per-bin norms sqrt(S_zz (S_nn + S_ee)), not by the norm of the sums: slopes (a
  // vessel) scale with k, and the norm of the sums would shrink m1 by mean(k) / rms(k) over
  // the band even at rest, where each bin's norm is exact.
  std::pair<double, double> first_moments() const {
    if (!(norm > 0)) return {0.0, 0.0};
    return {quad_n / norm, quad_e / norm};
  }
};

}  // namespace

BandEstimate estimate_band(const CrossSpectra& spectra, double low_hz, double high_hz) {
  BandEstimate b;
  b.low_hz = low_hz;
  b.high_hz = high_hz;
  // The cross-spectra are summed over the band before they are normalized: at speed one
  // encounter frequency holds waves of different wave numbers from different directions, and
  // a per-bin normalization by their slopes' rms weights the steeper (following-sea) side up
  // (docs/spectral.md "Vessel at speed").
  BinSums sums;
  double peak = -1.0;
  std::size_t k_peak = 0;
  for (std::size_t k = 0; k < spectra.s.size(); ++k) {
    if (!in_band(spectra.freq_hz[k], low_hz, high_hz)) continue;
    sums.add(spectra.s[k]);
    if (spectra.s[k](0, 0).real() > peak) {
      peak = spectra.s[k](0, 0).real();
      k_peak = k;
    }
  }
  b.bins = sums.bins;
  if (b.bins == 0)
    throw DataError("no spectral bin lies in the band [" + std::to_string(low_hz) + ", " + std::to_string(high_hz) +
                    "] Hz (bins are " + std::to_string(spectra.df_hz()) + " Hz apart)");
  if (!(sums.zz > 0)) throw DataError("the band [" + std::to_string(low_hz) + ", " + std::to_string(high_hz) + "] Hz holds no energy");
  std::tie(b.a1, b.b1) = sums.first_moments();
  if (sums.horizontal > 0) {
    b.a2 = sums.nn_minus_ee / sums.horizontal;
    b.b2 = 2.0 * sums.ne / sums.horizontal;
  }
  b.confidence = sums.coherence / sums.zz;
  b.dir_from_deg = direction_from_deg(b.a1, b.b1);
  b.spread_deg = first_moment_spread_deg(b.a1, b.b1);
  b.energy = sums.zz * spectra.df_hz();
  b.hs_m = 4.0 * std::sqrt(b.energy);
  // The peak direction: the moments of the peak bin and its neighbours within the band.
  BinSums at_peak;
  for (std::size_t k = (k_peak == 0 ? 0 : k_peak - 1); k <= std::min(spectra.s.size() - 1, k_peak + 1); ++k)
    if (in_band(spectra.freq_hz[k], low_hz, high_hz)) at_peak.add(spectra.s[k]);
  const auto [a1_peak, b1_peak] = at_peak.first_moments();
  b.dir_peak_deg = direction_from_deg(a1_peak, b1_peak);
  // The peak between bins: the vertex of the parabola through the peak bin and its neighbours.
  double f_peak = spectra.freq_hz[k_peak];
  if (k_peak > 0 && k_peak + 1 < spectra.s.size()) {
    const double l = spectra.s[k_peak - 1](0, 0).real(), c = peak, r = spectra.s[k_peak + 1](0, 0).real();
    const double denominator = l - 2.0 * c + r;
    if (denominator < 0) f_peak += std::clamp(0.5 * (l - r) / denominator, -0.5, 0.5) * spectra.df_hz();
  }
  b.tp_s = 1.0 / f_peak;
  return b;
}

std::vector<PeakBand> peak_bands(const CrossSpectra& spectra, double low_hz, double high_hz, double min_fraction,
                                 double valley_ratio) {
  std::vector<std::size_t> bins;
  for (std::size_t k = 0; k < spectra.s.size(); ++k)
    if (in_band(spectra.freq_hz[k], low_hz, high_hz)) bins.push_back(k);
  if (bins.empty()) throw DataError("no spectral bin lies in [" + std::to_string(low_hz) + ", " + std::to_string(high_hz) + "] Hz");
  const std::size_t n = bins.size();
  std::vector<double> raw(n), smooth(n);
  for (std::size_t i = 0; i < n; ++i) raw[i] = spectra.s[bins[i]](0, 0).real();
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t j = (i == 0 ? 0 : i - 1); j <= std::min(n - 1, i + 1); ++j, ++count) sum += raw[j];
    smooth[i] = sum / count;
  }
  double total = 0.0;
  for (double e : raw) total += e;

  // Band edges as bin positions [begin, end); start from every local maximum, then merge the
  // bands whose valley is not deep enough or whose energy is too small, weakest first.
  struct Band {
    std::size_t begin, end, peak;
  };
  std::vector<Band> bands;
  std::vector<std::size_t> peaks;
  for (std::size_t i = 0; i < n; ++i) {
    const bool left = i == 0 || smooth[i] > smooth[i - 1];
    const bool right = i + 1 == n || smooth[i] >= smooth[i + 1];
    if (left && right) peaks.push_back(i);
  }
  if (peaks.empty()) peaks.push_back(static_cast<std::size_t>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin()));
  std::size_t begin = 0;
  for (std::size_t p = 0; p < peaks.size(); ++p) {
    std::size_t end = n;
    if (p + 1 < peaks.size()) {
      const auto valley = std::min_element(smooth.begin() + static_cast<long>(peaks[p]), smooth.begin() + static_cast<long>(peaks[p + 1]) + 1);
      end = static_cast<std::size_t>(valley - smooth.begin());
      if (end == peaks[p]) ++end;
    }
    bands.push_back({begin, end, peaks[p]});
    begin = end;
  }
  auto energy = [&](const Band& b) {
    double e = 0.0;
    for (std::size_t i = b.begin; i < b.end; ++i) e += raw[i];
    return total > 0 ? e / total : 0.0;
  };
  auto valley_ok = [&](std::size_t i) {  // between bands i and i + 1
    const double v = smooth[bands[i].end];
    return v < valley_ratio * std::min(smooth[bands[i].peak], smooth[bands[i + 1].peak]);
  };
  for (;;) {
    if (bands.size() < 2) break;
    // The weakest band that fails a test merges into the neighbour across its shallower valley.
    long worst = -1;
    double worst_energy = 2.0;
    for (std::size_t i = 0; i < bands.size(); ++i) {
      const bool shallow = (i > 0 && !valley_ok(i - 1)) || (i + 1 < bands.size() && !valley_ok(i));
      const double e = energy(bands[i]);
      if ((shallow || e < min_fraction) && e < worst_energy) {
        worst_energy = e;
        worst = static_cast<long>(i);
      }
    }
    if (worst < 0) break;
    const auto w = static_cast<std::size_t>(worst);
    std::size_t into;
    if (w == 0) into = 1;
    else if (w + 1 == bands.size()) into = w - 1;
    else into = smooth[bands[w - 1].end] >= smooth[bands[w].end] ? w - 1 : w + 1;  // across the higher valley
    Band merged{std::min(bands[w].begin, bands[into].begin), std::max(bands[w].end, bands[into].end),
                smooth[bands[w].peak] >= smooth[bands[into].peak] ? bands[w].peak : bands[into].peak};
    const std::size_t first = std::min(w, into);
    bands.erase(bands.begin() + static_cast<long>(first), bands.begin() + static_cast<long>(first) + 2);
    bands.insert(bands.begin() + static_cast<long>(first), merged);
  }
  std::vector<PeakBand> out;
  const double half_bin = 0.5 * spectra.df_hz();
  for (std::size_t i = 0; i < bands.size(); ++i) {
    PeakBand b;
    b.low_hz = i == 0 ? low_hz : spectra.freq_hz[bins[bands[i].begin]] - half_bin;
    b.high_hz = i + 1 == bands.size() ? high_hz : spectra.freq_hz[bins[bands[i].end - 1]] + half_bin;
    b.energy_fraction = energy(bands[i]);
    out.push_back(b);
  }
  return out;
}

}  // namespace wavedir::spectral
