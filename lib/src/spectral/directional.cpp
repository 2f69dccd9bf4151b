#include "wavedir/spectral/directional.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <Eigen/Dense>

#include "wavedir/core/angles.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/spectral/moments.hpp"

namespace wavedir::spectral {
namespace {

constexpr int kDirections = static_cast<int>(360.0 / kDirStepDeg);

bool in_band(double f, double low, double high) { return f >= low - 1e-12 && f <= high + 1e-12; }

// Scales `d` so that it sums to 1 / kDirStepDeg (a density per degree); all zero stays zero.
void normalize(std::vector<double>& d) {
  double sum = 0.0;
  for (double v : d) sum += v;
  if (sum > 0)
    for (double& v : d) v /= sum * kDirStepDeg;
}

// EMEP's exponential form fitted exactly to the four moments: the maximum (Shannon) entropy
// distribution D = exp(l0 + l1 cos + l2 sin + l3 cos 2 + l4 sin 2) whose moments are m. Newton's
// method on the convex dual F(l) = log sum exp(l.g) - l.m (gradient E[g] - m, Hessian Cov[g]),
// with backtracking; moments outside the realizable set make l grow, so the iterations are capped.
std::vector<double> emep(const Eigen::Vector4d& m) {
  std::vector<Eigen::Vector4d> g(static_cast<std::size_t>(kDirections));
  for (int i = 0; i < kDirections; ++i) {
    const double t = deg_to_rad(i * kDirStepDeg);
    g[static_cast<std::size_t>(i)] << std::cos(t), std::sin(t), std::cos(2 * t), std::sin(2 * t);
  }
  auto weights = [&](const Eigen::Vector4d& l, double& log_z) {
    std::vector<double> w(g.size());
    double top = -1e300;
    for (std::size_t i = 0; i < g.size(); ++i) top = std::max(top, l.dot(g[i]));
    double z = 0.0;
    for (std::size_t i = 0; i < g.size(); ++i) z += (w[i] = std::exp(l.dot(g[i]) - top));
    for (double& v : w) v /= z;
    log_z = top + std::log(z);
    return w;
  };
  Eigen::Vector4d l = Eigen::Vector4d::Zero();
  double log_z = 0.0;
  std::vector<double> p = weights(l, log_z);
  for (int iteration = 0; iteration < 200; ++iteration) {
    Eigen::Vector4d mean = Eigen::Vector4d::Zero();
    for (std::size_t i = 0; i < g.size(); ++i) mean += p[i] * g[i];
    Eigen::Matrix4d cov = -mean * mean.transpose();
    for (std::size_t i = 0; i < g.size(); ++i) cov += p[i] * g[i] * g[i].transpose();
    const Eigen::Vector4d gradient = mean - m;
    if (gradient.lpNorm<Eigen::Infinity>() < 1e-10) break;
    const Eigen::Vector4d step = (cov + 1e-12 * Eigen::Matrix4d::Identity()).ldlt().solve(gradient);
    const double f = log_z - l.dot(m);
    double t = 1.0, log_z_new = 0.0;
    std::vector<double> p_new;
    for (int k = 0; k < 40; ++k, t *= 0.5) {
      p_new = weights(l - t * step, log_z_new);
      if (log_z_new - (l - t * step).dot(m) <= f - 0.25 * t * gradient.dot(step)) break;
    }
    l -= t * step;
    p = std::move(p_new);
    log_z = log_z_new;
  }
  return p;
}

}  // namespace

Method method_from_name(const std::string& name) {
  if (name == "moments") return Method::Moments;
  if (name == "mem") return Method::Mem;
  if (name == "emep") return Method::Emep;
  throw std::invalid_argument("unknown directional method '" + name + "'");
}

const char* method_name(Method method) {
  switch (method) {
    case Method::Mem: return "mem";
    case Method::Emep: return "emep";
    default: return "moments";
  }
}

std::vector<double> directional_distribution(double a1, double b1, double a2, double b2, Method method) {
  std::vector<double> d(static_cast<std::size_t>(kDirections), 0.0);
  if (method == Method::Moments) {
    for (int i = 0; i < kDirections; ++i) {
      const double t = deg_to_rad(i * kDirStepDeg);
      d[static_cast<std::size_t>(i)] =
          std::max(0.0, 1.0 + 2.0 * (a1 * std::cos(t) + b1 * std::sin(t) + a2 * std::cos(2 * t) + b2 * std::sin(2 * t)));
    }
  } else if (method == Method::Emep) {
    if (1.0 - (a1 * a1 + b1 * b1) < 1e-9) {  // a single direction: all of it in the nearest grid direction
      d[static_cast<std::size_t>(std::lround(direction_from_deg(a1, b1) / kDirStepDeg)) % d.size()] = 1.0;
    } else {
      d = emep(Eigen::Vector4d(a1, b1, a2, b2));
    }
  } else {
    const std::complex<double> c1(a1, b1), c2(a2, b2);
    const double denominator = 1.0 - std::norm(c1);
    if (denominator < 1e-9) {  // a single direction: all of it in the nearest grid direction
      const auto i = static_cast<std::size_t>(std::lround(direction_from_deg(a1, b1) / kDirStepDeg)) % d.size();
      d[i] = 1.0;
    } else {
      const std::complex<double> phi1 = (c1 - c2 * std::conj(c1)) / denominator, phi2 = c2 - c1 * phi1;
      const double numerator = std::max(0.0, std::real(1.0 - phi1 * std::conj(c1) - phi2 * std::conj(c2)));
      for (int i = 0; i < kDirections; ++i) {
        const double t = deg_to_rad(i * kDirStepDeg);
        const std::complex<double> e1 = std::polar(1.0, -t), e2 = std::polar(1.0, -2.0 * t);
        d[static_cast<std::size_t>(i)] = numerator / std::max(1e-300, std::norm(1.0 - phi1 * e1 - phi2 * e2));
      }
    }
  }
  normalize(d);
  return d;
}

DirectionalSpectrum directional_spectrum(const CrossSpectra& spectra, double low_hz, double high_hz, Method method) {
  DirectionalSpectrum out;
  for (std::size_t k = 0; k < spectra.s.size(); ++k) {
    if (!in_band(spectra.freq_hz[k], low_hz, high_hz)) continue;
    const Moments m = moments_at(spectra.s[k]);
    std::vector<double> d = directional_distribution(m.a1, m.b1, m.a2, m.b2, method);
    const double e = std::max(0.0, spectra.s[k](0, 0).real());
    for (double& v : d) v *= e;
    out.freq_hz.push_back(spectra.freq_hz[k]);
    out.density.push_back(std::move(d));
  }
  return out;
}

SystemDirections system_directions(const DirectionalSpectrum& spectrum, double low_hz, double high_hz) {
  std::vector<double> e(static_cast<std::size_t>(kDirections), 0.0);
  for (std::size_t k = 0; k < spectrum.freq_hz.size(); ++k)
    if (in_band(spectrum.freq_hz[k], low_hz, high_hz))
      for (std::size_t i = 0; i < e.size(); ++i) e[i] += spectrum.density[k][i];
  SystemDirections out;
  const auto peak = std::max_element(e.begin(), e.end()) - e.begin();
  out.dir_peak_deg = static_cast<double>(peak) * kDirStepDeg;
  double c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double t = deg_to_rad(static_cast<double>(i) * kDirStepDeg);
    c += e[i] * std::cos(t);
    s += e[i] * std::sin(t);
  }
  out.dir_mean_deg = wrap360(rad_to_deg(std::atan2(s, c)));
  return out;
}

std::string directional_spectrum_csv(const DirectionalSpectrum& spectrum) {
  std::string text = "freq_hz,dir_from_deg,density_m2_per_hz_per_deg\n";
  for (std::size_t k = 0; k < spectrum.freq_hz.size(); ++k) {
    for (std::size_t i = 0; i < spectrum.density[k].size(); ++i) {
      io::append_number(text, spectrum.freq_hz[k]);
      text += ',';
      io::append_number(text, static_cast<double>(i) * kDirStepDeg);
      text += ',';
      io::append_number(text, spectrum.density[k][i]);
      text += '\n';
    }
  }
  return text;
}

}  // namespace wavedir::spectral
