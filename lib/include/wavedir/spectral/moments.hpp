#pragma once
// Directional moments of a first-order (heave-pitch-roll or heave-displacement) record and the
// estimates over a frequency band (Longuet-Higgins et al. 1963; Kuik et al. 1988). Signs and
// the "from" convention are derived in docs/spectral.md: with S = conj(Z) X and X along the
// propagation direction lagging Z by 90 degrees, Im S_zn / norm is the cosine and Im S_ze / norm
// the sine of the direction the waves come FROM, clockwise from north.
#include <string>
#include <vector>

#include "wavedir/spectral/welch.hpp"

namespace wavedir::spectral {

// Normalized Fourier coefficients of the directional distribution at one frequency:
// a1 = Im S_zn / sqrt(S_zz (S_nn + S_ee)), b1 = Im S_ze / (same), a2 = (S_nn - S_ee) / (S_nn + S_ee),
// b2 = 2 Re S_ne / (S_nn + S_ee); coherence = (|S_zn|^2 + |S_ze|^2) / (S_zz (S_nn + S_ee)), in [0, 1]
// for a single progressive wave train equal to 1. All zero where a density is zero.
struct Moments {
  double a1 = 0.0, b1 = 0.0, a2 = 0.0, b2 = 0.0;
  double coherence = 0.0;
};
Moments moments_at(const Matrix3c& s);

// Direction (from, clockwise from north, [0, 360)) of the first moments: atan2(b1, a1).
double direction_from_deg(double a1, double b1);
// First-moment circular spread sigma1 = sqrt(2 (1 - m1)), m1 = hypot(a1, b1) clamped to 1, in
// degrees (for a cos^2s((theta - theta0) / 2) distribution m1 = s / (s + 1): s = 10 gives 24.43).
double first_moment_spread_deg(double a1, double b1);

// The estimate over the bins whose frequency lies in [low_hz, high_hz]. The first moments are
// those of the band's sums: a1 = sum Im S_zn / sum sqrt(S_zz (S_nn + S_ee)), b1 likewise with
// S_ze (equal to the S_zz-weighted per-bin a1, b1 when each bin holds one wave number; not
// biased by the mix of wave numbers an encounter bin holds at speed); a2 = sum (S_nn - S_ee) /
// sum (S_nn + S_ee), b2 = 2 sum Re S_ne / (same).
struct BandEstimate {
  double low_hz = 0.0, high_hz = 0.0;
  double dir_from_deg = 0.0;  // mean direction Dm: atan2(b1, a1) of the band
  double dir_peak_deg = 0.0;  // peak direction Dp: the same of the peak bin and its two neighbours
  double spread_deg = 0.0;    // first-moment spread of the band's a1, b1
  double tp_s = 0.0;          // 1 / frequency of the S_zz peak in the band (parabolic refinement)
  double hs_m = 0.0;          // 4 sqrt(m0) of S_zz over the band
  double confidence = 0.0;    // S_zz-weighted coherence
  double a1 = 0.0, b1 = 0.0, a2 = 0.0, b2 = 0.0;  // the band's moments
  double energy = 0.0;        // m0 over the band, channel 0's units squared
  int bins = 0;
};
// DataError when no bin lies in the band or the band holds no energy.
BandEstimate estimate_band(const CrossSpectra& spectra, double low_hz, double high_hz);

// Frequency of the largest S_zz in [low_hz, high_hz] (bin centre); DataError when none.
double peak_frequency_hz(const CrossSpectra& spectra, double low_hz, double high_hz);

// The spectrum's separate peaks within [low_hz, high_hz]: local maxima of S_zz (smoothed over
// three bins) that hold at least `min_fraction` of the energy of [low_hz, high_hz] between the
// valleys that separate them, a valley being lower than `valley_ratio` times the smaller of
// its two peaks. Returns the bands (ordered by frequency, touching at the valleys); one band
// (the whole range) when the spectrum has a single peak.
struct PeakBand {
  double low_hz = 0.0, high_hz = 0.0;
  double energy_fraction = 0.0;
};
std::vector<PeakBand> peak_bands(const CrossSpectra& spectra, double low_hz, double high_hz, double min_fraction,
                                 double valley_ratio = 0.5);

}  // namespace wavedir::spectral
