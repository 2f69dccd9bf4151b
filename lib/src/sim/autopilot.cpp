#include "wavedir/sim/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wavedir/core/angles.hpp"

namespace wavedir::sim {

double Pid::update(double error, double measurement_rate, double dt, double feedforward) {
  const double unsat = feedforward + g_.kp * error + g_.ki * (integral_ + error * dt) - g_.kd * measurement_rate;
  const double out = std::clamp(unsat, lo_, hi_);
  const bool pushing_out = (unsat > hi_ && error > 0.0) || (unsat < lo_ && error < 0.0);
  if (!pushing_out) integral_ += error * dt;
  return out;
}

LosGuidance::LosGuidance(std::vector<Waypoint> waypoints, double lookahead_m, double acceptance_radius_m)
    : wp_(std::move(waypoints)), lookahead_(lookahead_m), accept_(acceptance_radius_m) {
  if (wp_.size() < 2) throw std::invalid_argument("LOS guidance needs at least two waypoints");
}

double LosGuidance::leg_heading(std::size_t leg) const {
  const Waypoint& a = wp_[leg % wp_.size()];
  const Waypoint& b = wp_[(leg + 1) % wp_.size()];
  return std::atan2(b.east - a.east, b.north - a.north);
}

double LosGuidance::desired_heading(double north, double east) {
  for (int guard = 0; guard < static_cast<int>(wp_.size()); ++guard) {
    const Waypoint& a = wp_[leg_];
    const Waypoint& b = wp_[(leg_ + 1) % wp_.size()];
    const double dn = b.north - a.north, de = b.east - a.east;
    const double len = std::hypot(dn, de);
    // Along-track distance left to the leg's end: switch legs within the acceptance radius or
    // once past the end, so an overshoot never makes the vehicle turn back.
    const double along = ((north - a.north) * dn + (east - a.east) * de) / len;
    if (len - along > accept_ && std::hypot(b.north - north, b.east - east) > accept_) break;
    leg_ = (leg_ + 1) % wp_.size();
    ++completed_;
  }
  const Waypoint& a = wp_[leg_];
  const Waypoint& b = wp_[(leg_ + 1) % wp_.size()];
  const double path = std::atan2(b.east - a.east, b.north - a.north);
  // Cross-track error, positive when the vehicle is to starboard of the path.
  const double cross = -(north - a.north) * std::sin(path) + (east - a.east) * std::cos(path);
  return wrap_pi(path - std::atan(cross / lookahead_));
}

}  // namespace wavedir::sim
