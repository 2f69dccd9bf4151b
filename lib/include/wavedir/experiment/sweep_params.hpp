#pragma once
// The `sweep` config section (docs/sweep.md), declared once, and its typed form: which config
// keys `wavedir sweep` varies over which values, over which seeds, whether it samples the grid,
// how many trials run at once and which shard of the plan this run is.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"

namespace wavedir::experiment {

// One varied key ("train.lr") and its values, in the order given.
struct SweepAxis {
  std::string key;
  std::vector<nlohmann::json> values;
};

struct SweepSample {
  int trials = 0;          // configurations drawn from the grid, without replacement
  std::uint64_t seed = 0;
};

// sweep.search "halving": synchronous successive halving (docs/sweep.md). Every configuration
// trains min_epochs epochs; the best 1/eta of them by `metric` (the mean over seeds) train on to
// min_epochs x eta, and so on, the last rung being train.epochs.
struct SweepHalving {
  int min_epochs = 1;
  int eta = 3;
  std::string metric = "angular_score_deg";
};

// sweep.search "random": one dotted key of sweep.space and its distribution
// (core/distribution.hpp), with the key's declaration (its type and range).
struct SweepDraw {
  std::string key;
  nlohmann::json distribution;
  params::Param param;
};

struct SweepConfig {
  // Plan order: the paper's Table II keys first (window.n, train.model.hidden,
  // train.model.layers, train.lr), then the others alphabetically; the first varies slowest.
  std::vector<SweepAxis> grid;
  std::vector<std::uint64_t> seeds{0};
  std::optional<SweepSample> sample;
  std::string search = "grid";  // "grid" | "halving" | "random"
  SweepHalving halving;
  // Random search: `trials` configurations, each key of `space` drawn from its distribution
  // (configuration i from Rng::derived(space_seed, i)), in plan order of the keys.
  nlohmann::json space = nlohmann::json::object();  // as given; read_sweep_config fills `space_draws`
  std::vector<SweepDraw> space_draws;
  int trials = 10;
  std::uint64_t space_seed = 0;
  int jobs = 1;
  int shard_index = 1, shard_count = 1;
  // Halving across jobs: only this rung (1-based); null or 0: every rung in this process. Null
  // stays out of the config (a job-placement key: it must not move the config's hash).
  std::optional<int> rung;
  int rung_number() const { return rung.value_or(0); }
  std::size_t max_points = 1000;  // the largest grid planned (sweep.max_points)
};

// The `sweep` section's declarations, bound to SweepConfig (core/param_binder.hpp): the grid
// as given; read_sweep_config checks it against the sections a trial starts from.
const params::SectionBinder<SweepConfig>& sweep_binder();
const params::Section& sweep_section();

// "K/N" with 1 <= K <= N; ConfigError naming sweep.shard otherwise.
std::pair<int, int> parse_shard(const std::string& text);

// From the resolved `sweep` section. Every grid key is checked against the declarations of
// `base_sections` (the sections a trial starts from: window, train, eval) before any work: an
// unknown key gets a "did you mean", a value that does not validate names the key and the value,
// keys the sweep sets itself (train.seed: sweep.seeds; train.threads: one per trial) are
// refused, and so is a grid of more than sweep.max_points configurations (named with its size,
// even one beyond any integer). ConfigError listing every problem.
// The epochs of each rung of successive halving for trainings of `epochs` epochs:
// min_epochs, min_epochs x eta, ... while below `epochs`, then `epochs` ({1, 3, 9, 27, 50} for
// 1, 3 and 50). ConfigError naming sweep.halving.min_epochs when it is above `epochs`.
std::vector<int> halving_rungs(const SweepHalving& halving, int epochs);

SweepConfig read_sweep_config(const nlohmann::json& sweep_section_json,
                                   const std::vector<const params::Section*>& base_sections);

// One configuration of the grid: its index in the full grid (plan order) and the varied keys'
// values ({"train.lr": 0.001, "window.n": 10}).
struct SweepPoint {
  std::size_t index = 0;
  nlohmann::json params = nlohmann::json::object();
};

// The keys a sweep varies, in plan order: the grid's axes, or random search's space.
std::vector<std::string> varied_keys(const SweepConfig& config);

// The indices in the full grid of the configurations a sweep plans: all of them in plan order,
// or the sample's draw of them (still in plan order), deterministic for the sample's seed; for
// random search 0 .. sweep.trials - 1.
// ConfigError when the grid has more than config.max_points configurations, or the sample asks
// for more than the grid has.
std::vector<std::size_t> sweep_indices(const SweepConfig& config);
// The configuration at `index` of the full grid (random search: the index-th draw): a plan makes
// each one as it reaches it.
SweepPoint sweep_point(const SweepConfig& config, std::size_t index);
// Both at once: every planned configuration (throws Interrupted at SIGINT or SIGTERM).
std::vector<SweepPoint> sweep_points(const SweepConfig& config);

// `base` (whole config, sections as objects) with the point's values set at their dotted keys.
nlohmann::json apply_point(const nlohmann::json& base, const SweepPoint& point);

}  // namespace wavedir::experiment
