#pragma once
// Directional spectra S(f, theta) = S_zz(f) D(f, theta) from the first and second moments of
// each bin (docs/spectral.md "Directional spectra"), theta the direction the waves come FROM:
//   moments  the truncated Fourier series (Longuet-Higgins et al. 1963)
//            D = (1 / 2 pi) (1 + 2 (a1 cos + b1 sin + a2 cos 2 + b2 sin 2)), its negative lobes
//            cut to zero and D renormalized;
//   mem      the maximum entropy estimate of Lygre and Krogstad (1986): with c1 = a1 + i b1,
//            c2 = a2 + i b2, phi1 = (c1 - c2 conj(c1)) / (1 - |c1|^2), phi2 = c2 - c1 phi1,
//            D = (1 / 2 pi) (1 - phi1 conj(c1) - phi2 conj(c2)) / |1 - phi1 e^-i theta - phi2 e^-2i theta|^2.
//   emep     the exponential form of the extended maximum entropy method (Hashimoto 1997) at
//            order 2, fitted exactly to the four moments: D = exp(l0 + l1 cos + l2 sin + l3 cos 2 +
//            l4 sin 2), the distribution of largest Shannon entropy with those moments (Newton
//            iterations; Hashimoto's error model and its order selection by AIC are not included).
// D is evaluated on a grid of kDirStepDeg and renormalized there to sum to 1 / kDirStepDeg per degree.
#include <string>
#include <vector>

#include "wavedir/spectral/welch.hpp"

namespace wavedir::spectral {

enum class Method { Moments, Mem, Emep };
Method method_from_name(const std::string& name);  // "moments", "mem" or "emep"; std::invalid_argument otherwise
const char* method_name(Method method);

constexpr double kDirStepDeg = 2.0;  // 180 directions: 0, 2, ..., 358

// D(theta) of one bin's moments on the grid (per degree: sums to 1 over the grid times the step).
std::vector<double> directional_distribution(double a1, double b1, double a2, double b2, Method method);

// S(f, theta) over the bins in [low_hz, high_hz]: one row of directions per bin, m^2 / Hz / deg
// (channel 0's units squared).
struct DirectionalSpectrum {
  std::vector<double> freq_hz;
  std::vector<std::vector<double>> density;  // [bin][direction]
};
DirectionalSpectrum directional_spectrum(const CrossSpectra& spectra, double low_hz, double high_hz, Method method);

// The directions of a system (a band of the spectrum): E(theta) = sum over its bins of
// S(f, theta) df; peak = the grid direction of the largest E, mean = atan2(sum E sin, sum E cos).
struct SystemDirections {
  double dir_peak_deg = 0.0, dir_mean_deg = 0.0;
};
SystemDirections system_directions(const DirectionalSpectrum& spectrum, double low_hz, double high_hz);

// The CSV of docs/spectral.md: "freq_hz,dir_from_deg,density_m2_per_hz_per_deg", one row per
// bin and direction, bins ascending, directions 0 .. 360 - kDirStepDeg.
std::string directional_spectrum_csv(const DirectionalSpectrum& spectrum);

}  // namespace wavedir::spectral
