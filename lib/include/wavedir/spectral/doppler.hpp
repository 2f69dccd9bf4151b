#pragma once
// Deep-water Doppler shift of a vessel at speed U whose course makes the angle mu with the
// waves' propagation (docs/spectral.md): w_e = w - k U cos mu, k = w^2 / g. With a = U cos mu > 0
// (following seas) w_e peaks at w* = g / (2 a), where w_e = g / (4 a); encounter frequencies
// below that come from three wave frequencies, and waves slower than a (w > 2 w*) have w_e < 0
// and appear 180 degrees off.
#include <optional>
#include <string>
#include <vector>

namespace wavedir::spectral {

constexpr double kGravity = 9.80665;

// Encounter frequency (Hz, signed) of the wave frequency f_hz for a = U cos mu (m/s).
double encounter_hz(double f_hz, double a_mps);
// The wave frequency (Hz) of the encounter frequency fe_hz > 0: the unique root in head seas
// (a <= 0), the lower-branch root (f < f*) in following seas; nullopt when fe is above the
// largest encounter frequency g / (8 pi a) of following seas.
std::optional<double> wave_hz(double fe_hz, double a_mps);
// f* = g / (4 pi a): the wave frequency above which following-sea encounter frequencies are
// ambiguous; infinity for a <= 0.
double turning_wave_hz(double a_mps);

// The Doppler hazards of a stretch of motion at a = U cos mu for an encounter peak fe_peak_hz,
// the sea's band taken as [f_p / factor, factor f_p] around the peak's wave frequency f_p
// (docs/spectral.md "Flags"), each by name:
//   doppler_fold      the peak has no lower-branch root, or f* < factor f_p: encounter
//                     frequencies of the band come from several wave frequencies;
//   doppler_reversed  2 f* = g / (2 pi a) < max_hz: waves the method reads at rest have negative
//                     encounter frequencies and come back 180 degrees off (their slopes, which
//                     scale with k, are not small);
//   doppler_hidden    max(f_p / sqrt(factor), min_hz), the low edge of the band's lower half in
//                     log frequency, has an encounter frequency below min_hz: the Doppler shift
//                     hides an energetic part of the sea below the search.
// Head and beam seas (a <= 0) have none.
struct DopplerCheck {
  std::optional<double> wave_peak_hz;  // f_p: the lower-branch root of fe_peak_hz
  std::vector<std::string> hazards;
};
DopplerCheck doppler_check(double fe_peak_hz, double a_mps, double min_hz, double max_hz, double factor);

}  // namespace wavedir::spectral
