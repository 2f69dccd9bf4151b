#include "wavedir/spectral/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/spectral/doppler.hpp"

namespace wavedir::spectral {
namespace {

int segment_samples(const Record& record, const SpectralConfig& config) {
  return static_cast<int>(std::lround(config.segment_s * record.rate_hz));
}

double max_hz(const Record& record, const SpectralConfig& config) {
  const double nyquist = 0.5 * record.rate_hz;
  const double wanted = config.max_hz > 0 ? config.max_hz : (config.mode == Mode::Vessel ? kVesselMaxHz : nyquist);
  return std::min(wanted, nyquist);
}

}  // namespace

nlohmann::json Estimate::to_json() const {
  nlohmann::json j = {{"dir_from_deg", band.dir_from_deg},
                      {"spread_deg", band.spread_deg},
                      {"spread_definition", "first-moment circular spread sqrt(2 (1 - m1)), m1 = hypot(a1, b1)"},
                      {"tp_s", tp_s},
                      {"tp_kind", tp_is_encounter ? "encounter" : "wave"},
                      {"hs_m", band.hs_m},
                      {"hs_total_m", hs_total_m},
                      {"confidence", band.confidence},
                      {"band_hz", {band.low_hz, band.high_hz}},
                      {"moments", {{"a1", band.a1}, {"b1", band.b1}, {"a2", band.a2}, {"b2", band.b2}}},
                      {"segments", segments},
                      {"df_hz", df_hz},
                      {"flag", flag}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& b : bands)
    list.push_back({{"band_hz", {b.low_hz, b.high_hz}}, {"dir_from_deg", b.dir_from_deg}, {"spread_deg", b.spread_deg},
                    {"energy_fraction", b.energy_fraction}});
  j["bands"] = list;
  if (vessel) {
    j["vessel"] = {{"speed_mps", speed_mps}, {"u_cos_mu_mps", u_cos_mu}, {"rel_dir_deg", rel_dir_deg},
                   {"tp_encounter_s", band.tp_s},
                   {"turning_wave_hz", std::isfinite(turning_wave_hz) ? nlohmann::json(turning_wave_hz) : nlohmann::json()}};
  }
  return j;
}

Estimate estimate_intervals(const Record& record, const std::vector<Interval>& intervals, const SpectralConfig& config) {
  const int n = segment_samples(record, config);
  if (n < 8)
    throw ConfigError("spectral.segment_s: " + std::to_string(config.segment_s) + " s is fewer than 8 samples at " +
                      std::to_string(record.rate_hz) + " Hz");
  WelchAccumulator welch(n, record.rate_hz);
  double vn = 0.0, ve = 0.0, yaw_c = 0.0, yaw_s = 0.0;
  long samples = 0;
  long longest = 0;
  for (const auto& in : intervals) {
    const Piece& p = record.pieces[in.piece];
    longest = std::max(longest, in.end - in.begin);
    for (long s : segment_starts(in.begin, in.end, n)) {
      throw_if_interrupted();  // one check per segment: a long record has thousands
      welch.add(p.z.data() + s, p.north.data() + s, p.east.data() + s);
      if (record.mode == Mode::Vessel) {
        for (long i = s; i < s + n; ++i) {
          vn += p.vel_north[static_cast<std::size_t>(i)];
          ve += p.vel_east[static_cast<std::size_t>(i)];
          yaw_c += std::cos(p.yaw[static_cast<std::size_t>(i)]);
          yaw_s += std::sin(p.yaw[static_cast<std::size_t>(i)]);
        }
        samples += n;
      }
    }
  }
  if (welch.segments() == 0) {
    // Say what would work: the longest power-of-two segment that fits (a coarser frequency step).
    const double stretch_s = static_cast<double>(longest) / record.rate_hz;
    double fits = 1.0;
    while (fits * 2.0 <= stretch_s) fits *= 2.0;
    char text[320];
    std::snprintf(text, sizeof text,
                  "the record is shorter than one segment: its longest unbroken stretch is %.2f s, spectral.segment_s is %g s",
                  stretch_s, config.segment_s);
    std::string message = text;
    if (stretch_s >= 2.0) {
      std::snprintf(text, sizeof text, " (--set spectral.segment_s=%g fits, with a frequency step of %g Hz)", fits, 1.0 / fits);
      message += text;
    }
    throw DataError(message);
  }
  CrossSpectra spectra = welch.result();
  if (record.mode == Mode::Vessel && config.vessel_heave == VesselHeave::Accel) {
    // The acceleration is w_e^2 times the elevation, at the encounter frequency the hull feels.
    std::vector<double> gain;
    for (double f : spectra.freq_hz) gain.push_back(1.0 / std::pow(2.0 * kPi * f, 2));
    spectra.scale_channel0(gain);
  }
  const double low = config.min_hz, high = max_hz(record, config);
  if (!(high > low)) throw ConfigError("spectral.min_hz: " + std::to_string(low) + " Hz is not below the highest frequency " + std::to_string(high) + " Hz");

  Estimate e;
  e.segments = welch.segments();
  e.df_hz = spectra.df_hz();
  if (config.band_given) {
    e.band = estimate_band(spectra, config.band_low_hz, config.band_high_hz);
  } else {
    const double fp = peak_frequency_hz(spectra, low, high);
    e.band = estimate_band(spectra, std::max(low, 0.5 * fp), std::min(high, 2.0 * fp));
  }
  e.hs_total_m = estimate_band(spectra, low, high).hs_m;
  e.tp_s = e.band.tp_s;
  const auto peaks = peak_bands(spectra, low, high, config.bands_min_fraction);
  if (peaks.size() > 1) {
    for (const auto& p : peaks) {
      const BandEstimate b = estimate_band(spectra, p.low_hz, p.high_hz);
      e.bands.push_back({p.low_hz, p.high_hz, b.dir_from_deg, b.spread_deg, p.energy_fraction});
    }
  }
  if (record.mode == Mode::Vessel && samples > 0) {
    e.vessel = true;
    vn /= static_cast<double>(samples);
    ve /= static_cast<double>(samples);
    e.speed_mps = std::hypot(vn, ve);
    const double from = deg_to_rad(e.band.dir_from_deg);
    e.u_cos_mu = -(vn * std::cos(from) + ve * std::sin(from));  // along the propagation (towards)
    e.turning_wave_hz = turning_wave_hz(e.u_cos_mu);
    e.rel_dir_deg = wrap180(e.band.dir_from_deg - rad_to_deg(std::atan2(yaw_s, yaw_c)));
    const auto f_wave = wave_hz(1.0 / e.band.tp_s, e.u_cos_mu);
    if (!f_wave || e.turning_wave_hz < config.doppler_factor * *f_wave) {
      e.flag = "doppler";
      e.tp_is_encounter = true;
    } else {
      e.tp_s = 1.0 / *f_wave;
    }
  }
  return e;
}

Analysis analyse(const Record& record, const SpectralConfig& config) {
  Analysis a;
  std::vector<Interval> all;
  for (std::size_t i = 0; i < record.pieces.size(); ++i) all.push_back({i, 0, record.pieces[i].size()});
  a.whole = estimate_intervals(record, all, config);

  const int n = segment_samples(record, config);
  if (record.segmented) {
    std::map<int, std::vector<Interval>> by_transect;
    for (const auto& in : all) by_transect[record.pieces[in.piece].transect].push_back(in);
    for (const auto& [id, intervals] : by_transect) {
      long segments = 0;
      for (const auto& in : intervals) segments += static_cast<long>(segment_starts(in.begin, in.end, n).size());
      if (segments == 0) {
        ++a.transects_too_short;
        continue;
      }
      a.transects.emplace_back(id, estimate_intervals(record, intervals, config));
    }
  }
  if (config.window_s > 0) {
    for (long k = 0;; ++k) {
      const double t0 = record.start_time + static_cast<double>(k) * config.step_s;
      const double t1 = t0 + config.window_s;
      if (t1 > record.end_time + 0.5 / record.rate_hz) break;
      std::vector<Interval> intervals;
      long segments = 0;
      std::map<int, long> per_transect;
      for (std::size_t i = 0; i < record.pieces.size(); ++i) {
        const Piece& p = record.pieces[i];
        const long begin = std::max(0L, static_cast<long>(std::ceil((t0 - p.t0) * record.rate_hz - 1e-9)));
        const long end = std::min(p.size(), static_cast<long>(std::floor((t1 - p.t0) * record.rate_hz + 1e-9)));
        if (end - begin < n) continue;
        intervals.push_back({i, begin, end});
        const auto count = static_cast<long>(segment_starts(begin, end, n).size());
        segments += count;
        per_transect[p.transect] += count;
      }
      if (segments < 2) {
        ++a.windows_dropped;
        continue;
      }
      WindowEstimate w;
      w.start_s = t0;
      w.transect = per_transect.size() == 1 ? per_transect.begin()->first : -1;
      w.estimate = estimate_intervals(record, intervals, config);
      a.windows.push_back(std::move(w));
    }
  }
  return a;
}

}  // namespace wavedir::spectral
