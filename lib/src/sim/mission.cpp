#include "wavedir/sim/mission.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/sim/autopilot.hpp"
#include "wavedir/sim/heave_period.hpp"
#include "wavedir/sim/imu.hpp"
#include "wavedir/sim/route.hpp"
#include "wavedir/sim/sensor_noise.hpp"
#include "wavedir/sim/simulate.hpp"
#include "wavedir/sim/vehicle.hpp"

namespace wavedir::sim {

std::pair<double, double> offset_to_lat_lon(double lat0_deg, double lon0_deg, double north_m, double east_m) {
  constexpr double a = 6378137.0, e2 = 6.69437999014e-3;  // WGS84
  const double s = std::sin(deg_to_rad(lat0_deg));
  const double w = std::sqrt(1.0 - e2 * s * s);
  const double meridian = a * (1.0 - e2) / (w * w * w), normal = a / w;
  return {lat0_deg + rad_to_deg(north_m / meridian),
          lon0_deg + rad_to_deg(east_m / (normal * std::cos(deg_to_rad(lat0_deg))))};
}

MissionOutput run_mission(const SimConfig& cfg, const TrajectorySpec& spec, const WaveField& waves,
                          double wave_time_offset_s, Rng noise_rng, const std::function<void(std::size_t)>& progress) {
  MissionOutput out;
  const double dt = 1.0 / cfg.rate_hz;
  const double t_on = cfg.faults.stationary_start_s;
  const double t_stop = t_on + spec.duration_s;
  // The stop command is followed by braking (the hull still moves: no fault), then the rest
  // that clean must remove.
  const double t_rest = t_stop + (cfg.faults.stationary_end_s > 0.0 ? cfg.faults.braking_s : 0.0);
  const double t_total = t_rest + cfg.faults.stationary_end_s;
  const std::size_t rows = static_cast<std::size_t>(std::llround(t_total * cfg.rate_hz));
  out.mission_start_s = t_on;
  out.mission_end_s = t_stop;
  out.rest_start_s = t_rest;
  if (cfg.faults.stationary_start_s > 0.0) out.stationary.push_back({0.0, t_on - 0.5 * dt});
  if (cfg.faults.stationary_end_s > 0.0) out.stationary.push_back({t_rest, t_total});

  LosGuidance guidance(spec.kind == RouteKind::Transects ? transect_waypoints(spec.transects)
                                                         : flower_waypoints(spec.flower),
                       cfg.lookahead_m, cfg.acceptance_radius_m);
  Pid heading_pid(spec.heading_pid, -1.0, 1.0);
  Pid speed_pid(spec.speed_pid, cfg.vehicle.min_thrust_n, cfg.vehicle.max_thrust_n);
  SensorNoise noise(cfg.noise, noise_rng);
  HeavePeriodEstimator heave_period(cfg.heave_window_s, cfg.heave_hysteresis_m, cfg.heave_initial_s);

  VehicleState s;
  s.north = guidance.waypoints()[0].north;
  s.east = guidance.waypoints()[0].east;
  s.yaw = guidance.leg_heading(0);
  {
    // Start on the waves' quasi-static solution (floating with the surface, carried by the
    // orbital velocity) rather than level and still in a moving sea, which would kick the
    // first seconds of the log.
    const HullForcing f0 = hull_forcing(waves, cfg.vehicle.hull, s.north, s.east, s.yaw, wave_time_offset_s);
    s.heave = -f0.eta;
    s.roll = -f0.slope_y;
    s.pitch = f0.slope_x;
    s.drift_n = f0.vel_n;
    s.drift_e = f0.vel_e;
  }

  const auto& cols = log_columns();
  out.log.columns = cols;
  out.log.cells.reserve(rows * cols.size());
  std::vector<double> row(cols.size());
  const double wave_dir_deg = wrap360(cfg.wave_dir_deg);

  double hold_heading = s.yaw, prev_speed = 0.0, speed_sum = 0.0;
  std::size_t speed_n = 0, leg = guidance.leg();
  bool stopping = false;
  for (std::size_t k = 0; k < rows; ++k) {
    const double t = k * dt;
    const double tw = t + wave_time_offset_s;

    // Autopilot (discrete, at the log rate) on the true state: the INS is good enough that
    // its errors do not matter for steering.
    Controls u;
    const double cy = std::cos(s.yaw), sy = std::sin(s.yaw);
    const double vn = s.surge * cy + s.drift_n, ve = s.surge * sy + s.drift_e;
    const double along = vn * cy + ve * sy;  // signed speed along the heading
    const double along_rate = k > 0 ? (along - prev_speed) / dt : 0.0;
    prev_speed = along;
    if (t >= t_on) {
      double psi_d, speed_d;
      if (t < t_stop) {
        psi_d = guidance.desired_heading(s.north, s.east);
        speed_d = spec.speed_mps;
        if (guidance.leg() != leg || out.legs.empty()) {
          if (!out.legs.empty()) out.legs.back().t_end = t;
          leg = guidance.leg();
          out.legs.push_back({leg, wrap360(rad_to_deg(guidance.leg_heading(leg))), t, t});
        }
        speed_sum += std::hypot(vn, ve);
        ++speed_n;
        hold_heading = s.yaw;
      } else {
        if (!stopping) {
          stopping = true;
          speed_pid.reset();
          heading_pid.reset();
          if (!out.legs.empty()) out.legs.back().t_end = t;
        }
        psi_d = hold_heading;
        speed_d = 0.0;
      }
      u.turn_cmd = heading_pid.update(wrap_pi(psi_d - s.yaw), s.steer_rate, dt);
      u.thrust_cmd = speed_pid.update(speed_d - along, along_rate, dt);
    }

    const VehicleRates r = vehicle_rates(cfg.vehicle, waves, s, u, tw);
    const ImuSample m = noise.apply(ideal_imu(s, r, cfg.mag, cfg.alt_m), dt);
    const auto [lat, lon] = offset_to_lat_lon(cfg.lat_deg, cfg.lon_deg, s.north, s.east);
    const double period = heave_period.update(t, m.heave);

    double* p = row.data();
    *p++ = t;
    for (int j = 0; j < 3; ++j) *p++ = m.accel[j];
    for (int j = 0; j < 3; ++j) *p++ = m.gyro[j];
    for (int j = 0; j < 3; ++j) *p++ = m.mag[j];
    for (int j = 0; j < 3; ++j) *p++ = m.vel[j];
    *p++ = m.alt;
    *p++ = m.roll;
    *p++ = m.pitch;
    *p++ = m.yaw;
    for (int j = 0; j < 4; ++j) *p++ = m.quat[j];
    *p++ = period;
    *p++ = m.heave;
    *p++ = m.heave_accel;
    *p++ = lat;
    *p++ = lon;
    *p++ = wave_dir_deg;
    out.log.cells.insert(out.log.cells.end(), row.begin(), row.end());

    s = rk4_step(cfg.vehicle, waves, s, r, u, tw, dt);
    if ((k + 1) % 4096 == 0) {
      throw_if_interrupted();
      if (progress) progress(4096);
    }
  }
  if (progress) progress(rows % 4096);
  if (!stopping && !out.legs.empty()) out.legs.back().t_end = t_stop;
  out.mean_speed_mps = speed_n ? speed_sum / speed_n : 0.0;
  return out;
}

}  // namespace wavedir::sim
