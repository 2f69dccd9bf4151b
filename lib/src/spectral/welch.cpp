#include "wavedir/spectral/welch.hpp"

#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/FFT>

#include "wavedir/core/angles.hpp"

namespace wavedir::spectral {

void CrossSpectra::scale_channel0(const std::vector<double>& gain) {
  if (gain.size() != s.size()) throw std::invalid_argument("CrossSpectra::scale_channel0: one gain per bin");
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k].row(0) *= gain[k];
    s[k].col(0) *= gain[k];
  }
}

WelchAccumulator::WelchAccumulator(int segment_samples, double rate_hz) : n_(segment_samples), rate_hz_(rate_hz) {
  if (segment_samples < 8) throw std::invalid_argument("WelchAccumulator: a segment needs at least 8 samples");
  if (!(rate_hz > 0)) throw std::invalid_argument("WelchAccumulator: the rate must be positive");
  // Periodic Hann: w[i] = sin^2(pi i / n), so that overlapped halves sum to a constant.
  window_.resize(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    const double w = std::sin(kPi * i / n_);
    window_[static_cast<std::size_t>(i)] = w * w;
    window_power_ += w * w * w * w;
  }
  sum_.assign(static_cast<std::size_t>(n_ / 2), Matrix3c::Zero());
}

void WelchAccumulator::add(const double* z, const double* north, const double* east) {
  const double* channels[3] = {z, north, east};
  static thread_local Eigen::FFT<double> fft;
  tapered_.resize(static_cast<std::size_t>(n_));
  for (int c = 0; c < 3; ++c) {
    double mean = 0.0;
    for (int i = 0; i < n_; ++i) mean += channels[c][i];
    mean /= n_;
    for (int i = 0; i < n_; ++i) tapered_[static_cast<std::size_t>(i)] = (channels[c][i] - mean) * window_[static_cast<std::size_t>(i)];
    fft.fwd(spectra_[c], tapered_);  // X_k = sum x_i exp(-2 pi i k i / n), all n bins
  }
  for (int k = 1; k <= n_ / 2; ++k) {
    Eigen::Vector3cd x;
    for (int c = 0; c < 3; ++c) x(c) = spectra_[c][static_cast<std::size_t>(k)];
    sum_[static_cast<std::size_t>(k - 1)] += x.conjugate() * x.transpose();  // (i, j) = conj(X_i) X_j
  }
  ++segments_;
}

CrossSpectra WelchAccumulator::result() const {
  CrossSpectra out;
  WelchAccumulator copy = *this;
  copy.take_result(out);
  return out;
}

void WelchAccumulator::take_result(CrossSpectra& out) {
  if (segments_ == 0) throw std::logic_error("WelchAccumulator::result: no segment added");
  out.rate_hz = rate_hz_;
  out.segment_samples = n_;
  out.segments = segments_;
  const auto bins = static_cast<std::size_t>(n_ / 2);
  out.freq_hz.resize(bins);
  out.s.resize(bins);
  for (int k = 1; k <= n_ / 2; ++k) {
    // One-sided: the negative frequencies fold onto the positive ones, except at Nyquist.
    const double fold = (2 * k == n_) ? 1.0 : 2.0;
    const auto i = static_cast<std::size_t>(k - 1);
    out.freq_hz[i] = k * rate_hz_ / n_;
    out.s[i] = sum_[i] * (fold / (rate_hz_ * window_power_ * segments_));
    sum_[i].setZero();
  }
  segments_ = 0;
}

std::vector<long> segment_starts(long begin, long end, int segment_samples) {
  std::vector<long> starts;
  const long step = std::max(1, segment_samples / 2);
  for (long s = begin; s + segment_samples <= end; s += step) starts.push_back(s);
  return starts;
}

}  // namespace wavedir::spectral
