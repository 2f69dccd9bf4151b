#pragma once
// Deep-water Doppler shift of a vessel at speed U whose course makes the angle mu with the
// waves' propagation (docs/spectral.md): w_e = w - k U cos mu, k = w^2 / g. With a = U cos mu > 0
// (following seas) w_e peaks at w* = g / (2 a), where w_e = g / (4 a); encounter frequencies
// below that come from three wave frequencies, and waves slower than a (w > 2 w*) have w_e < 0
// and appear 180 degrees off.
#include <optional>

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

}  // namespace wavedir::spectral
