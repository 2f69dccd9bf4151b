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

constexpr double kAtRestMps = 0.2;  // below: vessel mode says the hull is at rest

struct SegmentMotion {
  double vel_north = 0.0, vel_east = 0.0, yaw = 0.0;  // m/s, m/s, rad
};

int segment_samples(const Record& record, const SpectralConfig& config) {
  return static_cast<int>(std::lround(config.segment_s * record.rate_hz));
}

double max_hz(const Record& record, const SpectralConfig& config) {
  const double nyquist = 0.5 * record.rate_hz;
  const double wanted = config.max_hz > 0 ? config.max_hz : (config.mode == Mode::Vessel ? kVesselMaxHz : nyquist);
  return std::min(wanted, nyquist);
}

// Mean velocity over ground and circular mean yaw of samples [s, s + n) of a vessel piece.
SegmentMotion segment_motion(const Piece& p, long s, int n) {
  SegmentMotion m;
  double c = 0.0, sn = 0.0;
  for (long i = s; i < s + n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    m.vel_north += p.vel_north[k];
    m.vel_east += p.vel_east[k];
    c += std::cos(p.yaw[k]);
    sn += std::sin(p.yaw[k]);
  }
  m.vel_north /= n;
  m.vel_east /= n;
  m.yaw = std::atan2(sn, c);
  return m;
}

// The vessel's part of an estimate, segment by segment: a window of a flower holds legs ~150
// degrees apart whose mean velocity is a fraction of the speed, so the Doppler check, the wave
// period and the relative direction are taken per segment (one straight stretch), and the
// estimate is flagged when any segment is.
void check_vessel(Estimate& e, const std::vector<SegmentMotion>& motions, const SpectralConfig& config, double low_hz, double high_hz) {
  e.vessel = true;
  const double from = deg_to_rad(e.band.dir_from_deg);
  const double fe_peak = 1.0 / e.band.tp_s;
  double speed = 0.0, a_sum = 0.0, a_max = -1e300, rel_c = 0.0, rel_s = 0.0, period = 0.0;
  std::vector<std::string> hazards;
  for (const auto& m : motions) {
    speed += std::hypot(m.vel_north, m.vel_east);
    const double a = -(m.vel_north * std::cos(from) + m.vel_east * std::sin(from));  // along the propagation (towards)
    a_sum += a;
    a_max = std::max(a_max, a);
    // docs/design.md §3's rel = yaw - dir (+90: waves from port), the learned models' target.
    const double rel = relative_direction(m.yaw, from);
    rel_c += std::cos(rel);
    rel_s += std::sin(rel);
    const DopplerCheck check = doppler_check(fe_peak, a, low_hz, high_hz, config.vessel.doppler_factor);
    if (!check.hazards.empty()) ++e.segments_flagged;
    for (const auto& h : check.hazards)
      if (std::find(hazards.begin(), hazards.end(), h) == hazards.end()) hazards.push_back(h);
    if (check.wave_peak_hz) period += 1.0 / *check.wave_peak_hz;
  }
  const auto count = static_cast<double>(motions.size());
  e.speed_mps = speed / count;
  e.u_cos_mu = a_sum / count;
  e.turning_wave_hz = turning_wave_hz(a_max);
  e.rel_dir_deg = rad_to_deg(std::atan2(rel_s, rel_c));
  for (const char* name : {"doppler_fold", "doppler_reversed", "doppler_hidden"})  // a fixed order
    if (std::find(hazards.begin(), hazards.end(), name) != hazards.end()) e.flags.push_back(name);
  if (hazards.empty()) {
    e.tp_s = period / count;  // the mean of the segments' wave periods
  } else {
    e.tp_is_encounter = true;
  }
  if (e.speed_mps < kAtRestMps)
    e.warnings.push_back("vessel mode on a hull at rest (mean speed " + std::to_string(e.speed_mps) +
                         " m/s): there is no Doppler shift to handle, and the buoy-like spectral.segment_s=64 and "
                         "spectral.min_hz=0.04 see swell that the vessel defaults (16 s, 0.1 Hz) cut off");
}

}  // namespace

std::string Estimate::flag_text() const {
  std::string text;
  for (const auto& f : flags) text += (text.empty() ? "" : ";") + f;
  return text;
}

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
                      {"dir_peak_deg", band.dir_peak_deg},
                      {"flag", flag_text()}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& b : bands)
    list.push_back({{"band_hz", {b.low_hz, b.high_hz}}, {"dir_from_deg", b.dir_from_deg}, {"dir_peak_deg", b.dir_peak_deg},
                    {"spread_deg", b.spread_deg}, {"energy_fraction", b.energy_fraction}, {"confidence", b.confidence},
                    {"leads", b.leads}});
  j["bands"] = list;
  if (vessel) {
    j["vessel"] = {{"speed_mps", speed_mps}, {"u_cos_mu_mps", u_cos_mu}, {"rel_dir_deg", rel_dir_deg},
                   {"segments_flagged", segments_flagged},
                   {"tp_encounter_s", band.tp_s},
                   {"turning_wave_hz", std::isfinite(turning_wave_hz) ? nlohmann::json(turning_wave_hz) : nlohmann::json()}};
  }
  return j;
}

Estimate estimate_intervals(const Record& record, const std::vector<Interval>& intervals, const SpectralConfig& config,
                            CrossSpectra* spectra_out) {
  const int n = segment_samples(record, config);
  if (n < 8)
    throw ConfigError("spectral.segment_s: " + std::to_string(config.segment_s) + " s is fewer than 8 samples at " +
                      std::to_string(record.rate_hz) + " Hz");
  WelchAccumulator welch(n, record.rate_hz);
  std::vector<SegmentMotion> motions;  // vessel mode: one per segment
  long longest = 0;
  for (const auto& in : intervals) {
    const Piece& p = record.pieces[in.piece];
    longest = std::max(longest, in.end - in.begin);
    for (long s : segment_starts(in.begin, in.end, n)) {
      throw_if_interrupted();  // one check per segment: a long record has thousands
      welch.add(p.z.data() + s, p.north.data() + s, p.east.data() + s);
      if (record.mode == Mode::Vessel) motions.push_back(segment_motion(p, s, n));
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
  if (record.mode == Mode::Vessel && config.vessel.heave == VesselHeave::Accel) {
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
  // The separate peaks; the headline is the band of the one that holds the most energy among
  // those coherent enough to carry a direction (docs/spectral.md "Several peaks"), never
  // the highest peak alone, nor an average of swell and wind sea.
  const auto peaks = peak_bands(spectra, low, high, config.bands.min_fraction);
  std::vector<BandEstimate> peak_estimates;
  for (const auto& p : peaks) peak_estimates.push_back(estimate_band(spectra, p.low_hz, p.high_hz));
  std::size_t lead = 0;
  bool coherent = false;
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    const bool ok = peak_estimates[i].confidence >= config.bands.min_confidence;
    if ((ok && !coherent) || (ok == coherent && peaks[i].energy_fraction > peaks[lead].energy_fraction)) lead = i;
    coherent = coherent || ok;
  }
  if (config.band_given) {
    e.band = estimate_band(spectra, config.band_low_hz, config.band_high_hz);
  } else {
    const double fp = peak_frequency_hz(spectra, peaks[lead].low_hz, peaks[lead].high_hz);
    e.band = estimate_band(spectra, std::max(peaks[lead].low_hz, 0.5 * fp), std::min(peaks[lead].high_hz, 2.0 * fp));
    // A peak in the first or last bin searched is where the search stopped, not the sea's peak.
    const double df = spectra.df_hz();
    if (fp - df < low - 1e-12) {
      e.flags.push_back("peak_at_min_hz");
      e.warnings.push_back("the spectral peak lies in the lowest bin searched (" + std::to_string(fp) + " Hz, spectral.min_hz = " +
                           std::to_string(low) + " Hz): the sea's peak may be lower; lower spectral.min_hz (and lengthen "
                           "spectral.segment_s, now " + std::to_string(config.segment_s) + " s, to resolve it)");
    }
    if (fp + df > high + 1e-12) {
      e.flags.push_back("peak_at_max_hz");
      e.warnings.push_back("the spectral peak lies in the highest bin searched (" + std::to_string(fp) + " Hz, spectral.max_hz = " +
                           std::to_string(high) + " Hz): the sea's peak may be higher; raise spectral.max_hz");
    }
  }
  if (e.band.confidence < config.bands.min_confidence) e.flags.push_back("low_confidence");
  e.hs_total_m = estimate_band(spectra, low, high).hs_m;
  e.tp_s = e.band.tp_s;
  if (peaks.size() > 1) {
    for (std::size_t i = 0; i < peaks.size(); ++i) {
      const BandEstimate& b = peak_estimates[i];
      e.bands.push_back({peaks[i].low_hz, peaks[i].high_hz, b.dir_from_deg, b.dir_peak_deg, b.spread_deg, peaks[i].energy_fraction,
                         b.confidence, !config.band_given && i == lead});
    }
  }
  if (record.mode == Mode::Vessel) check_vessel(e, motions, config, low, high);
  if (spectra_out) *spectra_out = std::move(spectra);
  return e;
}

std::optional<WindowEstimate> estimate_window(const Record& record, double t0, const SpectralConfig& config) {
  const int n = segment_samples(record, config);
  const double t1 = t0 + config.window_s;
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
  if (segments < 2) return std::nullopt;
  WindowEstimate w;
  w.start_s = t0;
  w.transect = per_transect.size() == 1 ? per_transect.begin()->first : -1;
  w.estimate = estimate_intervals(record, intervals, config);
  return w;
}

Analysis analyse(const Record& record, const SpectralConfig& config) {
  Analysis a;
  std::vector<Interval> all;
  for (std::size_t i = 0; i < record.pieces.size(); ++i) all.push_back({i, 0, record.pieces[i].size()});
  a.whole = estimate_intervals(record, all, config, &a.whole_spectra);
  a.min_hz = config.min_hz;
  a.max_hz = max_hz(record, config);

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
      if (t0 + config.window_s > record.end_time + 0.5 / record.rate_hz) break;
      if (auto w = estimate_window(record, t0, config)) {
        a.windows.push_back(std::move(*w));
      } else {
        ++a.windows_dropped;
      }
    }
  }
  return a;
}

}  // namespace wavedir::spectral
