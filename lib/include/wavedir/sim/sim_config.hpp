#pragma once
// Everything one simulation run needs, as plain structs. Filled from the `simulate` config
// section by simulate_binder().read (sim_params.hpp), where every field's default, range and
// help text are declared.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wavedir/sim/autopilot.hpp"
#include "wavedir/sim/imu.hpp"
#include "wavedir/sim/route.hpp"
#include "wavedir/sim/sea_state.hpp"
#include "wavedir/sim/sensor_noise.hpp"
#include "wavedir/sim/vehicle.hpp"

namespace wavedir::sim {

enum class RouteKind { Transects, Flower };

struct TrajectorySpec {
  RouteKind kind = RouteKind::Transects;
  TransectRoute transects;
  FlowerRoute flower;
  double duration_s = 60.0;  // mission time between the stationary periods
  double speed_mps = 0.8;
  PidGains heading_pid{1.2, 0.05, 0.4};   // turn command per rad of heading error
  PidGains speed_pid{60.0, 20.0, 0.0};    // N per m/s of speed error
  // Regular scenario only: this run's wave (the basin's setting), else the section's.
  std::optional<double> wave_height_m, wave_period_s;
};

struct FaultParams {
  double stationary_start_s = 5.0;  // motors off at the start
  double braking_s = 4.0;           // after the stop command, before the hull is at rest (not a fault)
  double stationary_end_s = 5.0;    // at rest at the end, after braking_s
  double dropouts_per_min = 0.5;
  double dropout_min_s = 0.2, dropout_max_s = 1.5;
  double spikes_per_min = 1.0;
  double nan_cells_per_min = 1.0;
  double spike_accel = 30.0;  // m/s^2
  double spike_gyro = 3.0;    // rad/s
  double spike_mag = 2.0;     // field units
};

struct SimConfig {
  double rate_hz = 40.0;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: one per core (the output does not depend on it)
  bool irregular = false;
  double wave_dir_deg = 290.0;
  double depth_m = 3.0;
  double regular_height_m = 0.15, regular_period_s = 2.0;
  IrregularSeaParams sea;  // mean_dir_rad is set from wave_dir_deg
  VehicleParams vehicle;
  double lookahead_m = 5.0, acceptance_radius_m = 2.0;
  SensorParams sensors;             // unscaled: the preset's values and explicit keys
  std::string sensor_preset = "ellipse-rtk";
  double noise_scale = 1.0;         // multiplies every sensor error (SensorParams::scaled)
  double integrator_step_s = 0.005; // the vehicle's fixed integration step, s
  double heave_window_s = 20.0, heave_hysteresis_m = 0.01, heave_initial_s = 5.0;
  double lat_deg = 48.4, lon_deg = -4.5, alt_m = 50.0;
  MagneticField mag{-0.01745, 1.1083, 1.0};
  FaultParams faults;
  std::vector<TrajectorySpec> trajectories;
};

}  // namespace wavedir::sim
