#pragma once
// Successive halving over a sweep's planned trials (sweep.search "halving", docs/sweep.md):
// every configuration trains the first rung's epochs, is scored, and only the best 1/eta of
// them (by the mean over seeds of sweep.halving.metric) train on from where they paused, rung by
// rung, to train.epochs.
//
// Synchronous, not asynchronous: a rung is ranked once all its trials are done, so which
// configurations go on depends only on the config, the seeds and the data, never on --jobs or on
// which trial finished first. A rung trial is a trial of the engine (its file, hash, reuse and
// Ctrl-C state as for the grid): "<trial id>-e<epochs>" with the rung's epochs in its sections;
// the last rung's trials are the grid's own trials (same id and hash), so a grid run and a
// halving run over the same folder share them. A configuration continues the state its previous
// rung paused with (OUT/trials/<trial id>-e<epochs>.pause), and so ends bit for bit as the grid's
// uninterrupted training; a missing pause state is a warning and a training from the start
// (the same result, later). The pause states are removed when the run ends.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/experiment/sweep_params.hpp"
#include "wavedir/experiment/trial_engine.hpp"
#include "wavedir/experiment/trial_front_end.hpp"

namespace wavedir::experiment {

struct HalvingRun {
  // Each configuration's trials at the last rung it reached, in plan order; run and reused
  // count the trials of every rung.
  TrialEngineResult trials;
  std::map<std::string, int> epochs_reached;  // group (configuration id) -> epochs
  // [{epochs, configurations, kept: [ids]}]: each rung, how many configurations it trained and
  // which went on (none after the last).
  nlohmann::json rungs = nlohmann::json::array();
};

// The plan's configurations for halving: plan order, each with its trials (one per seed), and
// the rungs' epochs.
struct HalvingPlan {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const TrialSpec*>> by_group;
  std::vector<int> rungs;
  int epochs = 0;  // train.epochs, the last rung
};
HalvingPlan halving_plan(const std::vector<TrialSpec>& specs, const SweepHalving& halving, int epochs);

// The trials of rung `rung` (0-based) of the configurations `alive`, each with where it
// continues from (the previous rung's pause state in `pause_from_dir`) and where it pauses
// (`pause_to_dir`, the folder of this rung's trial files). One process runs every rung with both
// folders its OUT/trials; a shard of a rung reads the merge's and writes its own.
struct RungTrials {
  std::vector<TrialSpec> specs;
  std::map<std::string, TrialContinuation> continuation;  // by spec id
};
RungTrials rung_trials(const HalvingPlan& plan, std::size_t rung, const std::vector<std::string>& alive,
                       const std::string& pause_from_dir, const std::string& pause_to_dir);

// The file name of the pause state of trial `trial_id` (the plan's id) after `epochs` epochs.
std::string pause_file_name(const std::string& trial_id, int epochs);

// The configurations of `alive` that go on after a rung, in plan order: the best 1/eta (at
// least one) by the mean over seeds of `halving.metric` in `trials` (group -> its trials at the
// rung); ties go to the earlier configuration, one with no ok trial ranks last.
std::vector<std::string> rung_survivors(const std::vector<std::string>& alive,
                                        const std::map<std::string, std::vector<TrialResult>>& trials,
                                        const SweepHalving& halving);

// Runs one rung trial: the spec and where its training starts and pauses.
using RunRungTrial =
    std::function<ScoredTrial(const TrialSpec& spec, const TrialContinuation& continuation, const std::function<void()>& epoch_done)>;

// `specs`: the sweep's plan (every configuration's trials for train.epochs = `epochs`, grouped by
// configuration, plan order). Ties in the ranking go to the earlier configuration of the plan;
// a configuration with no ok trial ranks last.
HalvingRun run_halving(const std::vector<TrialSpec>& specs, const SweepHalving& halving, int epochs,
                       const TrialEngineOptions& options, const RunRungTrial& run_trial, const TrialCallbacks& callbacks);

// One shard of rung `rung` (1-based) across jobs: the configurations OUT/rung-(R-1).json kept
// (every one at rung 1), each continuing from its pause state in OUT/trials, trained into
// options.trials_dir (the shard's own folder) and paused there. `rungs` and `epochs_reached`
// are those of the earlier rungs and this one (its `kept` empty: the merge decides).
// ConfigError: a rung out of range, no previous merge, or one of another plan (`plan_hash`).
HalvingRun run_halving_rung(const std::vector<TrialSpec>& specs, const SweepHalving& halving, int epochs, int rung,
                            const std::string& out_dir, const std::string& plan_hash, const TrialEngineOptions& options,
                            const RunRungTrial& run_trial, const TrialCallbacks& callbacks);

}  // namespace wavedir::experiment
