// Response by heading: at rel = 0, 45, 90, 135 and 180 deg, heave, roll and pitch are the
// model's transfer function at the encounter frequency applied to the hull-averaged
// elevation and slopes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "sim_test_util.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/sim/autopilot.hpp"
#include "wavedir/sim/sea_state.hpp"
#include "wavedir/sim/vehicle.hpp"

using namespace wavedir;
using namespace wavedir::sim;

TEST_CASE("response by heading matches H(w_e) times the hull-averaged forcing within 10 %", "[sim][response]") {
  const VehicleParams p;
  const double T = 2.5, depth = 3.0, U = 1.0, dt = 0.025;
  const WaveField w = regular_waves(0.15, T, 0.0, depth, 0.0);  // from north: yaw = rel
  struct Series {
    std::vector<double> t, heave, roll, pitch, f_heave, f_roll, f_pitch;
  };
  struct Result {
    double we;
    std::complex<double> x[3], hf[3];
  };
  std::vector<Result> results;
  for (double rel_deg : {0.0, 45.0, 90.0, 135.0, 180.0}) {
    const double yaw_d = deg_to_rad(rel_deg);
    VehicleState s;
    s.yaw = yaw_d;
    s.surge = U;
    s.thrust = thrust_for_speed(p, U);
    Pid heading({1.2, 0.05, 0.4}, -1.0, 1.0);
    Series z;
    for (int k = 0; k < static_cast<int>(160 / dt); ++k) {
      const double t = k * dt;
      Controls u{thrust_for_speed(p, U), heading.update(wrap_pi(yaw_d - s.yaw), s.steer_rate, dt)};
      const VehicleRates r = vehicle_rates(p, w, s, u, t);
      if (t >= 40.0) {  // transients of the 2nd-order systems (decay time < 2 s) long gone
        z.t.push_back(t);
        z.heave.push_back(s.heave);
        z.roll.push_back(s.roll);
        z.pitch.push_back(s.pitch);
        z.f_heave.push_back(-r.forcing.eta);
        z.f_roll.push_back(-r.forcing.slope_y);
        z.f_pitch.push_back(r.forcing.slope_x);
      }
      s = rk4_step(p, w, s, r, u, t, dt);
    }
    Result res;
    // The encounter frequency the hull actually sees, from its forcing.
    res.we = test::peak_frequency(z.f_heave, dt, 0.5, 8.0, 0.0005);
    const double k = wave_number(2 * kPi / T, depth);
    CHECK(res.we == Approx(2 * kPi / T + k * U * std::cos(yaw_d)).epsilon(0.03));
    const double periods[] = {p.heave_period_s, p.roll_period_s, p.pitch_period_s};
    const double damping[] = {p.heave_damping, p.roll_damping, p.pitch_damping};
    const std::vector<double>* resp[] = {&z.heave, &z.roll, &z.pitch};
    const std::vector<double>* forc[] = {&z.f_heave, &z.f_roll, &z.f_pitch};
    for (int d = 0; d < 3; ++d) {
      res.x[d] = test::fit_phasor(z.t, *resp[d], res.we);
      res.hf[d] = second_order_response(res.we, periods[d], damping[d]) * test::fit_phasor(z.t, *forc[d], res.we);
    }
    results.push_back(res);
  }
  const char* names[] = {"heave", "roll", "pitch"};
  for (int d = 0; d < 3; ++d) {
    double largest = 0.0;
    for (const auto& r : results) largest = std::max(largest, std::abs(r.hf[d]));
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      INFO(names[d] << " at rel " << 45 * i << " deg: simulated " << r.x[d] << ", H F " << r.hf[d]);
      if (std::abs(r.hf[d]) > 0.05 * largest) {
        // Complex error within 10 %: amplitude within 10 % and phase within 0.1 rad.
        CHECK(std::abs(r.x[d] - r.hf[d]) <= 0.10 * std::abs(r.hf[d]));
      } else {
        // No forcing in this direction (roll in head or following seas, pitch in beam
        // seas): no response either.
        CHECK(std::abs(r.x[d]) <= 0.10 * largest);
      }
    }
  }
  // Heading dependence: roll is largest in beam seas, pitch in head or following seas.
  CHECK(std::abs(results[2].x[1]) > 3.0 * std::abs(results[0].x[1]));
  CHECK(std::abs(results[0].x[2]) > 3.0 * std::abs(results[2].x[2]));
}
