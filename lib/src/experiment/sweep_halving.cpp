#include "wavedir/experiment/sweep_halving.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <spdlog/spdlog.h>

#include "wavedir/experiment/scored_trial.hpp"
#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string rung_suffix(int epochs) {
  char text[16];
  std::snprintf(text, sizeof text, "-e%03d", epochs);
  return text;
}

// The mean over the group's ok trials of `metric`; nullopt when none has it.
std::optional<double> group_score(const std::vector<TrialResult>& trials, const std::string& metric) {
  double sum = 0.0;
  int count = 0;
  for (const auto& t : trials) {
    const auto trial = scored_trial_from_record(t.record);
    if (!trial.ok || !trial.metrics.contains(metric) || !trial.metrics[metric].is_number()) continue;
    sum += trial.metrics[metric].get<double>();
    ++count;
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

}  // namespace

std::string pause_file_name(const std::string& trial_id, int epochs) { return trial_id + rung_suffix(epochs) + ".pause"; }

HalvingPlan halving_plan(const std::vector<TrialSpec>& specs, const SweepHalving& halving, int epochs) {
  HalvingPlan plan;
  plan.rungs = halving_rungs(halving, epochs);
  plan.epochs = epochs;
  for (const auto& s : specs) {
    if (!plan.by_group.count(s.group)) plan.order.push_back(s.group);
    plan.by_group[s.group].push_back(&s);
  }
  return plan;
}

RungTrials rung_trials(const HalvingPlan& plan, std::size_t rung, const std::vector<std::string>& alive,
                       const std::string& pause_from_dir, const std::string& pause_to_dir) {
  const int epochs = plan.rungs.at(rung);
  const int previous = rung == 0 ? 0 : plan.rungs[rung - 1];
  const bool final_rung = epochs == plan.epochs;
  RungTrials out;
  for (const auto& group : alive)
    for (const TrialSpec* base : plan.by_group.at(group)) {
      TrialSpec s = *base;
      // The last rung is the grid's trial itself; an earlier one is named and hashed apart.
      if (!final_rung) {
        s.id += rung_suffix(epochs);
        s.sections["halving_epochs"] = epochs;
      }
      const double share = static_cast<double>(epochs - previous) / static_cast<double>(plan.epochs);
      s.cost = base->cost * share;
      s.work = epochs - previous;
      TrialContinuation c;
      if (previous > 0) c.start_from = (fs::path(pause_from_dir) / pause_file_name(base->id, previous)).string();
      if (!final_rung) {
        c.pause_after_epoch = epochs;
        c.pause_path = (fs::path(pause_to_dir) / pause_file_name(base->id, epochs)).string();
      }
      out.continuation[s.id] = c;
      out.specs.push_back(std::move(s));
    }
  return out;
}

std::vector<std::string> rung_survivors(const std::vector<std::string>& alive,
                                        const std::map<std::string, std::vector<TrialResult>>& trials,
                                        const SweepHalving& halving) {
  const bool lower_is_better = metrics::metric_info(halving.metric).lower_is_better.value_or(true);
  using Ranked = std::pair<std::optional<double>, std::size_t>;  // (score, index in alive)
  std::vector<Ranked> ranked;
  for (std::size_t i = 0; i < alive.size(); ++i) {
    const auto it = trials.find(alive[i]);
    ranked.push_back({it == trials.end() ? std::nullopt : group_score(it->second, halving.metric), i});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [&](const Ranked& a, const Ranked& b) {
    if (a.first.has_value() != b.first.has_value()) return a.first.has_value();
    if (!a.first) return false;
    const double x = *a.first, y = *b.first;
    return lower_is_better ? (x < y) : (x > y);
  });
  const std::size_t keep = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(static_cast<double>(alive.size()) / static_cast<double>(halving.eta))));
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < keep && k < ranked.size(); ++k)
    if (ranked[k].first) kept.push_back(ranked[k].second);
  if (kept.empty() && !ranked.empty()) kept.push_back(ranked.front().second);  // nothing scored: the plan's first goes on
  std::sort(kept.begin(), kept.end());
  std::vector<std::string> out;
  for (const std::size_t i : kept) out.push_back(alive[i]);
  return out;
}

HalvingRun run_halving(const std::vector<TrialSpec>& specs, const SweepHalving& halving, int epochs,
                       const TrialEngineOptions& options, const RunRungTrial& run_trial, const TrialCallbacks& callbacks) {
  const HalvingPlan plan = halving_plan(specs, halving, epochs);
  HalvingRun out;
  std::map<std::string, std::vector<TrialResult>> last;  // group -> its trials at its last rung
  std::vector<std::string> alive = plan.order;
  std::vector<std::string> pauses;  // every pause state this run may have written
  for (std::size_t r = 0; r < plan.rungs.size(); ++r) {
    const int rung = plan.rungs[r];
    const bool final_rung = rung == epochs;
    const RungTrials trials = rung_trials(plan, r, alive, options.trials_dir, options.trials_dir);
    for (const auto& [id, c] : trials.continuation)
      if (!c.pause_path.empty()) pauses.push_back(c.pause_path);
    spdlog::info("sweep: halving rung {} epochs: {} configurations", rung, alive.size());
    const auto result = run_scored_trials(
        trials.specs, options,
        [&](const TrialSpec& spec, const std::function<void()>& epoch_done) {
          return run_trial(spec, trials.continuation.at(spec.id), epoch_done);
        },
        callbacks);
    out.trials.run += result.run;
    out.trials.reused += result.reused;
    for (const auto& group : alive) {
      last[group].clear();
      out.epochs_reached[group] = rung;
    }
    for (const auto& t : result.trials) last[t.spec.group].push_back(t);
    Json record = {{"epochs", rung}, {"configurations", alive.size()}, {"kept", Json::array()}};
    if (!final_rung) {
      alive = rung_survivors(alive, last, halving);
      record["kept"] = alive;
    }
    out.rungs.push_back(record);
    if (final_rung) break;
  }
  for (const auto& group : plan.order)
    for (auto& t : last[group]) out.trials.trials.push_back(std::move(t));
  // A finished run needs no pause state: every rung's trial file is there to be reused.
  std::error_code ec;
  for (const auto& p : pauses) fs::remove(p, ec);
  return out;
}

}  // namespace wavedir::experiment
