#pragma once
// Welch cross-spectra of three channels sampled uniformly (docs/spectral.md): Hann-windowed
// segments with 50 % overlap, each detrended by its mean, averaged. Channel 0 is the vertical
// (elevation, or anything in phase with it), 1 the north and 2 the east component (a horizontal
// displacement or a surface slope).
#include <complex>
#include <vector>

#include <Eigen/Core>

namespace wavedir::spectral {

using Matrix3c = Eigen::Matrix3cd;

// One-sided cross-spectral densities S_ij(f) = 2 E[conj(X_i(f)) X_j(f)] / (fs sum w^2), so that
// the sum of S_00 over the bins times df is the variance of channel 0 (Parseval, per segment).
// Bins 1 .. n/2 (the mean is not a frequency); S_ij = conj(S_ji).
struct CrossSpectra {
  double rate_hz = 0.0;
  int segment_samples = 0;
  int segments = 0;                // averaged segments
  std::vector<double> freq_hz;     // bin k: k rate / segment_samples
  std::vector<Matrix3c> s;         // one matrix per bin
  double df_hz() const { return rate_hz / segment_samples; }
  // Scales channel 0 by gain[k] per bin (S_00 by gain^2, S_0j by gain), e.g. to turn a
  // vertical acceleration into elevation; gain.size() must equal freq_hz.size().
  void scale_channel0(const std::vector<double>& gain);
};

// Sums segments of `segment_samples` samples; the caller chooses where they start.
class WelchAccumulator {
 public:
  // segment_samples >= 8; std::invalid_argument otherwise.
  WelchAccumulator(int segment_samples, double rate_hz);
  // Adds the segment z[0..n), north[0..n), east[0..n) with n = segment_samples.
  void add(const double* z, const double* north, const double* east);
  int segments() const { return segments_; }
  // The averaged spectra; std::logic_error when no segment was added.
  CrossSpectra result() const;
  // The same into `out`, reusing its storage (no allocation once it has held a result of this
  // segment length), and forgets the segments, for the next record.
  void take_result(CrossSpectra& out);

 private:
  int n_;
  double rate_hz_;
  std::vector<double> window_;
  double window_power_ = 0.0;  // sum w^2
  int segments_ = 0;
  std::vector<Matrix3c> sum_;
  // Per-segment workspaces, kept so that adding a segment does not allocate.
  std::vector<double> tapered_;
  std::vector<std::complex<double>> spectra_[3];
};

// Segment starts (sample indices) of a 50 %-overlap Welch over [begin, end): begin, begin + n/2,
// ... while the segment fits. Empty when end - begin < n.
std::vector<long> segment_starts(long begin, long end, int segment_samples);

}  // namespace wavedir::spectral
