#pragma once
// Heading-free cross-spectral features of one window of vessel motion (docs/spectral.md
// "Spectral features"): the input of a learned correction of the first-order method. The
// window's heave and body-frame slopes (along the hull = pitch, across = -roll, as vessel mode
// takes them) are Hann-tapered as one Welch segment; per frequency band (encounter
// frequency, Hz) the band's energy share and its moments a1, b1, a2, b2 in the body frame
// (estimate_band over the band's bins: x = bow, y = starboard, so atan2(b1, a1) is the
// direction the waves come from, clockwise from the bow, and the learning target rel =
// -atan2(b1, a1) for a first-order sea); then the peak frequency, log10 of the heave
// variance, the window's mean speed and the first-order direction over every band as (cos,
// sin). No heading enters: the features are those of docs/design.md's "body" family.
#include <string>
#include <vector>

#include "wavedir/spectral/welch.hpp"

namespace wavedir::spectral {

class WindowFeatures {
 public:
  // `band_edges_hz` ascending, at least two; `samples` per window at `rate_hz`. ConfigError
  // naming `key` when the edges are not ascending and positive, when a band holds no frequency
  // of the window (bins every rate / samples Hz; a band is [low, high)), when the highest
  // edge is above the Nyquist frequency, or when the window is shorter than two periods of the
  // lowest edge (`window_key` named beside it).
  WindowFeatures(std::vector<double> band_edges_hz, double rate_hz, int samples, const std::string& key,
                 const std::string& window_key);

  int bands() const { return static_cast<int>(edges_.size()) - 1; }
  int samples() const { return samples_; }
  // 5 per band then 5: the length of compute()'s output.
  int size() const { return 5 * bands() + 5; }
  // Their names: "band0_energy_share", "band0_a1", ..., "peak_hz", "log10_heave_var_m2",
  // "speed_mps", "first_order_cos", "first_order_sin".
  std::vector<std::string> names() const;

  // The features of the window z (heave, positive up, m), along (pitch slope), across (-roll
  // slope), each `samples()` values, and its mean speed (0 where unknown) into out[size()].
  // A flat window (no heave energy) gives zero energies and moments. No allocation after the
  // first call.
  void compute(const double* z, const double* along, const double* across, double speed_mps, double* out);

 private:
  std::vector<double> edges_;
  double rate_hz_;
  int samples_;
  std::vector<std::pair<double, double>> band_bins_hz_;  // each band's first and last bin frequency
  WelchAccumulator welch_;
  CrossSpectra spectra_;
};

}  // namespace wavedir::spectral
