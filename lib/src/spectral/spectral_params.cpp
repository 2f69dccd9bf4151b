// The `spectral` section: each parameter declared once (docs/design.md §2, §5).
#include "wavedir/spectral/spectral_params.hpp"

#include <algorithm>

#include "wavedir/core/error.hpp"

namespace wavedir::spectral {
namespace {

using params::Json;
using params::Type;

std::optional<std::string> check_band(const Json& v) {
  if (v.is_null()) return std::nullopt;
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    return "expected [low_hz, high_hz] or null (around the peak)";
  const double low = v[0].get<double>(), high = v[1].get<double>();
  if (!(low >= 0.0) || !(high > low)) return "expected 0 <= low_hz < high_hz, got " + v.dump();
  return std::nullopt;
}

}  // namespace

const params::Section& spectral_section() {
  static const params::Section s{
      "spectral",
      "training-free first-order cross-spectral estimate of the wave direction (docs/spectral.md)",
      {
          {"mode", Type::String, "buoy", {}, {}, {"buoy", "vessel"},
           "buoy: heave with east and north displacement (disp_up, disp_north, disp_east); vessel: heave acceleration "
           "(or heave) with the slopes from pitch and roll, turned to north and east by the yaw",
           {}},
          {"segment_s", Type::Number, Json(), 1.0, {}, {},
           "Welch segment length, s (Hann window, 50 % overlap); null: 64 s (buoy) or 16 s (vessel: a transect of the sea scenario lasts about 32 s)", {}},
          {"window_s", Type::Number, Json(), 1.0, {}, {},
           "sliding window for the series, s (at least two segments, 1.5 x segment_s); null: the whole record only", {}},
          {"step_s", Type::Number, Json(), 0.1, {}, {}, "step between window starts, s; null: half the window", {}},
          {"band_hz", Type::Json, Json(), {}, {}, {},
           "[low, high] Hz of the estimate (encounter frequency in vessel mode); null: half to twice the peak "
           "frequency, within [min_hz, max_hz]",
           check_band},
          {"min_hz", Type::Number, Json(), 0.0, {}, {},
           "lowest frequency searched for the peak and the bands, Hz; null: 0.04 Hz (buoy) or 0.1 Hz (vessel: "
           "the acceleration divided by w^4 turns low-frequency noise into spurious long waves)",
           {}},
          {"max_hz", Type::Number, Json(), 0.001, {}, {},
           "highest frequency searched, Hz; null: the Nyquist frequency (buoy) or 0.6 Hz (vessel: below the "
           "simulated hull's natural frequencies, 0.9 to 1.1 Hz, where its phases turn)",
           {}},
          {"max_gap_s", Type::Number, Json(), 0.0, {}, {},
           "a longer time step, s, breaks the record (no segment spans it); shorter ones are interpolated; null: "
           "max(1 s, 2.5 sample intervals), so one dropped sample (a step of two intervals) is bridged at any rate "
           "(1.95 s at 1.28 Hz) and a 40 Hz log breaks above 1 s",
           {}},
          {"bands.min_fraction", Type::Number, 0.1, 0.0, 1.0, {},
           "a separate spectral peak is reported as its own band when it holds at least this share of the energy", {}},
          {"bands.min_confidence", Type::Number, 0.25, 0.0, 1.0, {},
           "the headline is the band of the most energetic peak whose confidence (energy-weighted coherence of the "
           "vertical with the horizontal channels) reaches this; a headline below it is flagged `low_confidence`",
           {}},
          {"vessel.heave", Type::String, "accel", {}, {}, {"accel", "heave"},
           "vessel mode's vertical channel: heave_accel (no phase lead from the INS's heave filter) or heave_motion",
           {}},
          {"vessel.doppler_factor", Type::Number, 2.0, 0.0, {}, {},
           "F: in following seas a segment is flagged `doppler_fold` when the wave frequency g / (4 pi U cos mu), above "
           "which encounter frequencies are ambiguous, lies below F x the peak's wave frequency f_p, and `doppler_hidden` "
           "when f_p / sqrt(F) is seen below min_hz (docs/spectral.md \"Flags\")",
           {}},
          {"method", Type::String, "moments", {}, {}, {"moments", "mem", "emep"},
           "directional spectrum S(f, theta) of --spectrum and the systems' peak and mean directions: moments (the "
           "truncated Fourier series of a1 b1 a2 b2, negative lobes cut), mem (maximum entropy, Lygre and Krogstad "
           "1986) or emep (the exponential form of Hashimoto's extended maximum entropy, fitted to the four moments); "
           "the headline dir_from_deg is the band's moments whatever the method",
           {}},
          {"reference_dir_deg", Type::Number, Json(), 0.0, 359.999999, {},
           "known direction the waves come from, deg (a simulation's truth): the report's metrics then hold the "
           "errors of the whole record, the transects and the windows; null: no metrics",
           {}},
      }};
  return s;
}

SpectralConfig spectral_config_from_json(const Json& j) {
  SpectralConfig c;
  c.mode = j.at("mode").get<std::string>() == "vessel" ? Mode::Vessel : Mode::Buoy;
  const Json& segment = j.at("segment_s");
  c.segment_s = segment.is_null() ? (c.mode == Mode::Buoy ? kBuoySegmentS : kVesselSegmentS) : segment.get<double>();
  if (!j.at("window_s").is_null()) {
    c.window_s = j.at("window_s").get<double>();
    if (c.window_s < 1.5 * c.segment_s)
      throw ConfigError("spectral.window_s: " + std::to_string(c.window_s) + " s holds fewer than two " +
                        std::to_string(c.segment_s) + " s segments with 50 % overlap (needs at least 1.5 x spectral.segment_s)");
    c.step_s = j.at("step_s").is_null() ? 0.5 * c.window_s : j.at("step_s").get<double>();
  } else if (!j.at("step_s").is_null()) {
    throw ConfigError("spectral.step_s: given without spectral.window_s (the whole record has no step)");
  }
  const Json& band = j.at("band_hz");
  if (!band.is_null()) {
    c.band_given = true;
    c.band_low_hz = band[0].get<double>();
    c.band_high_hz = band[1].get<double>();
  }
  c.min_hz = j.at("min_hz").is_null() ? (c.mode == Mode::Buoy ? kBuoyMinHz : kVesselMinHz) : j.at("min_hz").get<double>();
  c.max_hz = j.at("max_hz").is_null() ? 0.0 : j.at("max_hz").get<double>();
  if (c.max_hz > 0 && c.max_hz <= c.min_hz) throw ConfigError("spectral.max_hz: must be above spectral.min_hz");
  c.max_gap_s = j.at("max_gap_s").is_null() ? 0.0 : j.at("max_gap_s").get<double>();
  if (!j.at("max_gap_s").is_null() && !(c.max_gap_s > 0))
    throw ConfigError("spectral.max_gap_s: must be above 0 s (null: relative to the sample rate)");
  c.bands_min_fraction = params::at(j, "bands.min_fraction").get<double>();
  c.bands_min_confidence = params::at(j, "bands.min_confidence").get<double>();
  c.vessel_heave = params::at(j, "vessel.heave").get<std::string>() == "heave" ? VesselHeave::Heave : VesselHeave::Accel;
  c.doppler_factor = params::at(j, "vessel.doppler_factor").get<double>();
  c.method = method_from_name(j.at("method").get<std::string>());
  if (!j.at("reference_dir_deg").is_null()) {
    c.has_reference = true;
    c.reference_dir_deg = j.at("reference_dir_deg").get<double>();
  }
  return c;
}

double resolved_max_gap_s(const SpectralConfig& config, double rate_hz) {
  if (config.max_gap_s > 0) return config.max_gap_s;
  return std::max(kMaxGapFloorS, kMaxGapSteps / rate_hz);
}

}  // namespace wavedir::spectral
