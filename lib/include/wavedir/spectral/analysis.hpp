#pragma once
// The estimate of a record (docs/spectral.md): Welch cross-spectra of the chosen samples, the
// separate peaks' bands, the headline band (configured, or half to twice the peak of the most
// energetic coherent peak band), its direction, spread, period and height, and in vessel mode
// the Doppler check. Whole record, per
// transect (segmented vessel logs) and per sliding window.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/spectral/moments.hpp"
#include "wavedir/spectral/record.hpp"

namespace wavedir::spectral {

// Samples [begin, end) of record.pieces[piece].
struct Interval {
  std::size_t piece = 0;
  long begin = 0, end = 0;
};

struct BandResult {
  double low_hz = 0.0, high_hz = 0.0, dir_from_deg = 0.0, dir_peak_deg = 0.0, spread_deg = 0.0, energy_fraction = 0.0;
  double confidence = 0.0;
  bool leads = false;  // the headline band lies in this one
};

struct Estimate {
  BandEstimate band;          // the estimate over the band; band.tp_s is in encounter frequency for a vessel
  double tp_s = 0.0;          // the period reported: the wave period where it can be resolved, else encounter
  bool tp_is_encounter = false;
  double hs_total_m = 0.0;    // 4 sqrt(m0) over [min_hz, max_hz]
  int segments = 0;           // Welch segments averaged (about 2 x segments degrees of freedom, less with overlap)
  double df_hz = 0.0;
  std::vector<BandResult> bands;  // the separate peaks when there are more than one
  // vessel mode
  bool vessel = false;
  // Per Welch segment (one straight stretch), then averaged over the segments:
  double speed_mps = 0.0;     // the mean of the segments' speeds over ground
  double u_cos_mu = 0.0;      // the mean of the segments' velocities along the propagation (> 0: following seas)
  double turning_wave_hz = 0.0;  // f* of the most following segment
  int segments_flagged = 0;   // segments with a Doppler hazard
  double rel_dir_deg = 0.0;   // circular mean of the segments' rel = yaw - dir of docs/design.md §3, (-180, 180]: +90 waves from port
  // Why the direction is not to be trusted, by name (docs/spectral.md "Flags"); empty: none.
  std::vector<std::string> flags;
  std::string flag_text() const;  // the names joined by ';'
  std::vector<std::string> warnings;  // what the user should change, naming the key
  nlohmann::json to_json() const;
};

// The estimate over `intervals`. DataError naming the shortfall when they hold no segment.
// `spectra`, when given, receives the cross-spectra (the vertical channel as elevation).
Estimate estimate_intervals(const Record& record, const std::vector<Interval>& intervals, const SpectralConfig& config,
                            CrossSpectra* spectra = nullptr);

struct WindowEstimate {
  double start_s = 0.0;
  int transect = -1;
  Estimate estimate;
};

// The window [t0, t0 + config.window_s) of `record`: the samples of each piece within it that hold
// a segment, estimated together; nullopt when they hold fewer than two segments. analyse()'s
// windows and the trailing estimate of a stream (spectral/trailing_estimate.hpp) are this one.
std::optional<WindowEstimate> estimate_window(const Record& record, double t0, const SpectralConfig& config);

struct Analysis {
  Estimate whole;
  CrossSpectra whole_spectra;           // of the whole record
  double min_hz = 0.0, max_hz = 0.0;    // the range searched
  std::vector<std::pair<int, Estimate>> transects;  // segmented vessel logs: per transect id
  int transects_too_short = 0;
  std::vector<WindowEstimate> windows;               // kept windows (config.window_s > 0)
  int windows_dropped = 0;                           // fewer than two segments after the cuts
};

// Whole record (DataError "shorter than one segment" when it holds none), then the transects
// and the windows.
Analysis analyse(const Record& record, const SpectralConfig& config);

}  // namespace wavedir::spectral
