#pragma once
// The `simulate` config section: every parameter declared once (name, type, default, range,
// help) for validation, --help and docs/parameters.md; and its conversion into a SimConfig.
#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/sim/sim_config.hpp"

namespace wavedir::sim {

// The `simulate` section's declarations, bound to SimConfig (core/param_binder.hpp); its rules
// across keys (an integrator step the vehicle's time constants allow, dropout_max_s >=
// dropout_min_s) run in validation, so `wavedir check` reports them.
const params::SectionBinder<SimConfig>& simulate_binder();
const params::Section& simulate_section();


// Refuses (ConfigError naming the vehicle key) a vehicle whose fastest time constant the fixed
// integration step h cannot resolve (h x |eigenvalue| > 1), before any work is done.
void check_integrator_step(const VehicleParams& vehicle, double h);

// The declared fields of one entry of simulate.trajectories (kind, duration_s, ...).
const std::vector<params::Param>& trajectory_fields();

// The trajectory list's own parser (used by the section's check): throws ConfigError with a
// message naming the entry and key, e.g. "/trajectories/2/kind: ...".
std::vector<TrajectorySpec> parse_trajectories(const nlohmann::json& list);

}  // namespace wavedir::sim
