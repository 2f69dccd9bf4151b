// Directional spectra by the truncated series and by maximum entropy, against hand-set seas
// (docs/spectral.md "Directional spectra").
#include <catch2/catch.hpp>

#include <cmath>

#include "synthetic.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/directional.hpp"

using namespace wavedir;
using namespace wavedir::spectral;

namespace {

double angle_error(double a, double b) { return std::abs(wrap180(a - b)); }

// The first two Fourier coefficients of a distribution on the grid.
std::pair<std::complex<double>, std::complex<double>> fourier(const std::vector<double>& d) {
  std::complex<double> c1, c2;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double t = deg_to_rad(static_cast<double>(i) * kDirStepDeg);
    c1 += d[i] * kDirStepDeg * std::polar(1.0, t);
    c2 += d[i] * kDirStepDeg * std::polar(1.0, 2 * t);
  }
  return {c1, c2};
}

// Local maxima of a periodic distribution above `fraction` of its largest value, in degrees.
std::vector<double> lobes(const std::vector<double>& d, double fraction) {
  const double top = *std::max_element(d.begin(), d.end());
  std::vector<double> out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double l = d[(i + d.size() - 1) % d.size()], r = d[(i + 1) % d.size()];
    if (d[i] > l && d[i] >= r && d[i] >= fraction * top) out.push_back(static_cast<double>(i) * kDirStepDeg);
  }
  return out;
}

}  // namespace

TEST_CASE("MEM and the truncated series on a cos-2s distribution's exact moments", "[spectral]") {
  // cos^2s((theta - 40) / 2), s = 10: c1 = m1 e^(i 40), m1 = s / (s + 1) = 0.909091;
  // c2 = m2 e^(i 80), m2 = s (s - 1) / ((s + 1) (s + 2)) = 90 / 132 = 0.681818.
  const double m1 = 10.0 / 11.0, m2 = 90.0 / 132.0, t0 = deg_to_rad(40.0);
  const double a1 = m1 * std::cos(t0), b1 = m1 * std::sin(t0), a2 = m2 * std::cos(2 * t0), b2 = m2 * std::sin(2 * t0);
  for (Method method : {Method::Mem, Method::Moments, Method::Emep}) {
    CAPTURE(method_name(method));
    const auto d = directional_distribution(a1, b1, a2, b2, method);
    REQUIRE(d.size() == 180);
    double sum = 0.0;
    for (double v : d) sum += v * kDirStepDeg;
    CHECK(sum == Approx(1.0));
    const auto [c1, c2] = fourier(d);
    CHECK(rad_to_deg(std::arg(c1)) == Approx(40.0).margin(0.01));
    // MEM and EMEP reproduce the two moments they were given (each the maximum entropy
    // distribution, of its entropy, that does).
    if (method != Method::Moments) {
      CHECK(std::abs(c1) == Approx(m1).margin(1e-3));
      CHECK(std::abs(c2) == Approx(m2).margin(1e-3));
    }
  }
  // The series has one lobe at 40 (and a back lobe at 220 of (1 - 2 m1 + 2 m2) / (1 + 2 m1 + 2 m2)
  // = 0.545 / 4.182 = 13 % of it).
  CHECK(lobes(directional_distribution(a1, b1, a2, b2, Method::Moments), 0.2) == std::vector<double>{40.0});
  // MEM splits this unimodal sea: its D is 1 / |1 - phi1 e^-i(theta - 40) - phi2 e^-2i(theta - 40)|^2
  // with real phi1 = m1 (1 - m2) / (1 - m1^2) = 1.66667, phi2 = (m2 - m1^2) / (1 - m1^2) = -0.83333,
  // whose maxima lie at cos(theta - 40) = -phi1 (1 - phi2) / (4 phi2) = 0.91667: 40 -+ 23.56 deg,
  // the grid directions 16 and 64 (a known failing of MEM with broad unimodal spreading, docs/spectral.md).
  CHECK(lobes(directional_distribution(a1, b1, a2, b2, Method::Mem), 0.5) == std::vector<double>{16.0, 64.0});
  // EMEP's exponential form does not split it: one lobe at 40, none behind above 5 %.
  CHECK(lobes(directional_distribution(a1, b1, a2, b2, Method::Emep), 0.05) == std::vector<double>{40.0});
  CHECK_THROWS_AS(method_from_name("mlm"), std::invalid_argument);
}

TEST_CASE("two systems at one frequency: MEM resolves both, the truncated series averages them", "[spectral]") {
  // Equal halves from 60 and 150, each cos-2s with s = 20 (m1 = 20 / 21, m2 = 380 / 462):
  // c1 = m1 (e^(i 60) + e^(i 150)) / 2, |c1| = m1 cos 45 = 0.6734 at 105;
  // c2 = m2 (e^(i 120) + e^(i 300)) / 2 = 0 (120 and 300 are opposite).
  const double m1 = 20.0 / 21.0, m2 = 380.0 / 462.0;
  const std::complex<double> c1 = 0.5 * m1 * (std::polar(1.0, deg_to_rad(60.0)) + std::polar(1.0, deg_to_rad(150.0)));
  const std::complex<double> c2 = 0.5 * m2 * (std::polar(1.0, deg_to_rad(120.0)) + std::polar(1.0, deg_to_rad(300.0)));
  CHECK(std::abs(c2) < 1e-12);
  const auto series = directional_distribution(c1.real(), c1.imag(), c2.real(), c2.imag(), Method::Moments);
  const auto one = lobes(series, 0.5);
  REQUIRE(one.size() == 1);
  CHECK(angle_error(one[0], 105.0) < 2.0);
  const auto mem = directional_distribution(c1.real(), c1.imag(), c2.real(), c2.imag(), Method::Mem);
  const auto peaks = lobes(mem, 0.5);
  CAPTURE(peaks);
  REQUIRE(peaks.size() == 2);
  CHECK(angle_error(peaks[0], 60.0) < 4.0);  // measured 58 and 152
  CHECK(angle_error(peaks[1], 150.0) < 4.0);
  const auto emep_peaks = lobes(directional_distribution(c1.real(), c1.imag(), c2.real(), c2.imag(), Method::Emep), 0.5);
  CAPTURE(emep_peaks);
  REQUIRE(emep_peaks.size() == 2);
  CHECK(angle_error(emep_peaks[0], 60.0) < 8.0);
  CHECK(angle_error(emep_peaks[1], 150.0) < 8.0);
}

TEST_CASE("a two-system sea: each system's peak and mean direction from S(f, theta)", "[spectral]") {
  // Swell around 0.08 Hz from 250 and wind sea around 0.25 Hz from 20, each cos-2s with s = 20;
  // a buoy, 1800 s at 2 Hz. The systems are the bands of the separate peaks.
  auto sea = test::cos2s_sea(0.05, 0.12, [](double f) { return std::exp(-std::pow((f - 0.08) / 0.01, 2)); }, 0.05, 20.0, 250.0, 400, 61);
  const auto wind = test::cos2s_sea(0.16, 0.4, [](double f) { return std::exp(-std::pow((f - 0.25) / 0.04, 2)); }, 0.03, 20.0, 20.0, 600, 62);
  sea.insert(sea.end(), wind.begin(), wind.end());
  auto c = spectral_binder().read(params::with_defaults(spectral_section(), {}));
  const Analysis a = analyse(build_record(test::kBuoyColumns, test::buoy_rows(sea, 2.0, 1800.0), c), c);
  REQUIRE(a.whole.bands.size() == 2);
  for (Method method : {Method::Mem, Method::Moments, Method::Emep}) {
    CAPTURE(method_name(method));
    const auto spectrum = directional_spectrum(a.whole_spectra, a.min_hz, a.max_hz, method);
    const auto swell = system_directions(spectrum, a.whole.bands[0].low_hz, a.whole.bands[0].high_hz);
    const auto wind_sea = system_directions(spectrum, a.whole.bands[1].low_hz, a.whole.bands[1].high_hz);
    CAPTURE(swell.dir_peak_deg, swell.dir_mean_deg, wind_sea.dir_peak_deg, wind_sea.dir_mean_deg);
    CHECK(angle_error(swell.dir_mean_deg, 250.0) < 3.0);
    CHECK(angle_error(wind_sea.dir_mean_deg, 20.0) < 3.0);
    // The series peaks at the systems' directions (measured 252 and 20); MEM splits each cos-2s
    // (s = 20) system into two lobes about 18 degrees either side (see above), so its peak is one
    // of them (232 and 4); EMEP follows the swell's two or three bins, whose moments this finite
    // sea realizes two-lobed, to a lobe 18 degrees off (232; the wind sea at 18).
    const double peak_tolerance = method == Method::Moments ? 4.0 : 22.0;
    CHECK(angle_error(swell.dir_peak_deg, 250.0) < peak_tolerance);
    CHECK(angle_error(wind_sea.dir_peak_deg, 20.0) < peak_tolerance);
  }
  // The CSV layout: a header, then one row per bin and direction.
  const auto spectrum = directional_spectrum(a.whole_spectra, a.min_hz, a.max_hz, Method::Mem);
  const std::string csv = directional_spectrum_csv(spectrum);
  CHECK(csv.rfind("freq_hz,dir_from_deg,density_m2_per_hz_per_deg\n", 0) == 0);
  CHECK(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) == 1 + spectrum.freq_hz.size() * 180);
  // The density integrates to the variance: sum over bins and directions of S df dtheta = m0.
  double m0 = 0.0, zz = 0.0;
  for (const auto& row : spectrum.density)
    for (double v : row) m0 += v * kDirStepDeg * a.whole_spectra.df_hz();
  for (std::size_t k = 0; k < a.whole_spectra.s.size(); ++k)
    if (a.whole_spectra.freq_hz[k] >= a.min_hz - 1e-12 && a.whole_spectra.freq_hz[k] <= a.max_hz + 1e-12)
      zz += a.whole_spectra.s[k](0, 0).real() * a.whole_spectra.df_hz();
  CHECK(m0 == Approx(zz).epsilon(1e-9));
}
