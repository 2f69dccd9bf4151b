#pragma once
// Guidance and control of the USV: line-of-sight (LOS) waypoint guidance gives the desired
// heading; PID autopilots on heading (-> steering command) and speed (-> thrust command) run
// at the log rate, as a discrete controller on the vehicle's computer would.
#include <cstddef>
#include <vector>

namespace wavedir::sim {

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

// Parallel PID with the derivative on the measurement (no kick on set-point steps) and
// conditional integration (anti-windup: the integrator stops while the output saturates
// in the direction of the error).
class Pid {
 public:
  Pid(PidGains gains, double out_min, double out_max) : g_(gains), lo_(out_min), hi_(out_max) {}
  // error = set point - measurement; measurement_rate = d(measurement)/dt; returns the command.
  double update(double error, double measurement_rate, double dt, double feedforward = 0.0);
  void reset() { integral_ = 0.0; }

 private:
  PidGains g_;
  double lo_, hi_;
  double integral_ = 0.0;
};

struct Waypoint {
  double north, east;
};

// Follows the polyline wp[0] -> wp[1] -> ...; when the last waypoint is reached the route
// starts again from the first (a mission repeated until its duration ends).
class LosGuidance {
 public:
  LosGuidance(std::vector<Waypoint> waypoints, double lookahead_m, double acceptance_radius_m);
  // Desired heading (rad, clockwise from north) at position (north, east); advances the
  // active leg when the vehicle is within the acceptance radius of its end or past it.
  double desired_heading(double north, double east);
  std::size_t leg() const { return leg_; }  // active leg: from waypoint leg_ to leg_ + 1 (mod size)
  std::size_t legs_completed() const { return completed_; }
  double leg_heading(std::size_t leg) const;  // heading of the straight leg, rad
  const std::vector<Waypoint>& waypoints() const { return wp_; }

 private:
  std::vector<Waypoint> wp_;
  double lookahead_, accept_;
  std::size_t leg_ = 0, completed_ = 0;
};

}  // namespace wavedir::sim
