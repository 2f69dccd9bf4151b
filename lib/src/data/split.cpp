// The train/test split of the windows (docs/design.md §4.1), and what share of the windows a
// split of whole groups can hold out: whole files or transects move together, so
// split.test_fraction is a target such a split may miss, and it says so.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "wavedir/core/error.hpp"
#include "wavedir/core/rng.hpp"
#include "wavedir/data/window.hpp"

namespace wavedir::data {
namespace {

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * share);
  return text;
}

}  // namespace

double test_share(const Split& split) {
  const double all = static_cast<double>(split.train.size() + split.test.size());
  return all > 0.0 ? static_cast<double>(split.test.size()) / all : 0.0;
}

std::string group_split_note(const std::vector<std::int64_t>& group_windows, const std::vector<bool>& held_out,
                             double fraction, const std::string& group_word) {
  double total = 0.0, held = 0.0;
  for (std::size_t g = 0; g < group_windows.size(); ++g) {
    total += static_cast<double>(group_windows[g]);
    if (held_out[g]) held += static_cast<double>(group_windows[g]);
  }
  if (total <= 0.0 || fraction <= 0.0) return "";
  const double reached = held / total;
  if (std::abs(reached - fraction) <= kSplitShareTolerance) return "";
  std::string note = "the split holds out " + percent(reached) + " of the windows, not split.test_fraction " +
                     percent(fraction) + ": it holds out whole " + group_word + "s";
  // The closest share any choice of groups reaches (at least one left on each side), when the
  // groups are few enough to try every choice.
  const std::size_t groups = group_windows.size();
  if (groups < 2 || groups > 20) return note;
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t best_mask = 0;
  for (std::uint32_t mask = 1; mask + 1 < (1u << groups); ++mask) {
    double share = 0.0;
    for (std::size_t g = 0; g < groups; ++g)
      if (mask & (1u << g)) share += static_cast<double>(group_windows[g]);
    share /= total;
    if (std::abs(share - fraction) < std::abs(best - fraction)) {
      best = share;
      best_mask = mask;
    }
  }
  note += "; the closest share " + std::to_string(groups) + " " + group_word + "s allow is " + percent(best);
  if (group_word == "input file") {
    std::string list;
    for (std::size_t g = 0; g < groups; ++g)
      if (best_mask & (1u << g)) list += (list.empty() ? "" : ",") + std::to_string(g);
    note += " (--set 'window.split.test_trajectories=[" + list + "]')";
  }
  return note;
}

namespace {

// Holds out whole groups (transects or trajectories) in a seeded random order until the test
// share reaches the fraction; at least one group stays in training.
Split split_by_groups(const std::vector<WindowRef>& windows, const std::vector<std::int64_t>& group_of, double fraction,
                      std::uint64_t seed, const std::set<std::int64_t>& forced_test, const std::string& group_word) {
  std::map<std::int64_t, std::int64_t> sizes;
  for (auto g : group_of) ++sizes[g];
  std::set<std::int64_t> test_groups = forced_test;
  if (forced_test.empty()) {
    std::vector<std::int64_t> order;
    for (const auto& kv : sizes) order.push_back(kv.first);
    Rng rng(seed);
    rng.shuffle(order);
    const double target = fraction * static_cast<double>(windows.size());
    std::int64_t taken = 0;
    for (std::size_t i = 0; i + 1 < order.size() && static_cast<double>(taken) < target; ++i) {
      test_groups.insert(order[i]);
      taken += sizes[order[i]];
    }
  }
  Split s;
  for (std::size_t i = 0; i < windows.size(); ++i) (test_groups.count(group_of[i]) ? s.test : s.train).push_back(i);
  if (forced_test.empty()) {  // a chosen set of groups is what the user asked for
    std::vector<std::int64_t> group_windows;
    std::vector<bool> held_out;
    for (const auto& kv : sizes) {
      group_windows.push_back(kv.second);
      held_out.push_back(test_groups.count(kv.first) > 0);
    }
    s.note = group_split_note(group_windows, held_out, fraction, group_word);
  }
  return s;
}

}  // namespace

Split split_windows(const std::vector<WindowRef>& windows, const WindowConfig& config, int trajectories) {
  Split s;
  const double f = config.split.test_fraction;
  if (config.split.method == "random") {
    std::vector<std::size_t> order(windows.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    Rng rng(config.split.seed);
    rng.shuffle(order);
    const auto n_test = static_cast<std::size_t>(std::llround(f * static_cast<double>(windows.size())));
    s.test.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n_test));
    s.train.assign(order.begin() + static_cast<std::ptrdiff_t>(n_test), order.end());
  } else if (config.split.method == "block") {
    // Per transect: the last share of its windows is test; training windows must end before the
    // first test window starts, so the n-1 windows in between are dropped (no shared rows).
    std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < windows.size(); ++i) groups[{windows[i].trajectory, windows[i].transect}].push_back(i);
    for (const auto& kv : groups) {
      const auto& idx = kv.second;
      const auto n_test = static_cast<std::size_t>(std::llround(f * static_cast<double>(idx.size())));
      if (n_test == 0) {
        s.train.insert(s.train.end(), idx.begin(), idx.end());
        continue;
      }
      const std::int64_t cut = windows[idx[idx.size() - n_test]].start;
      for (std::size_t j = 0; j < idx.size(); ++j) {
        const auto& w = windows[idx[j]];
        if (j >= idx.size() - n_test) {
          s.test.push_back(idx[j]);
        } else if (w.start + config.n - 1 < cut) {
          s.train.push_back(idx[j]);
        }
      }
    }
  } else if (config.split.method == "transect") {
    std::vector<std::int64_t> group(windows.size());
    for (std::size_t i = 0; i < windows.size(); ++i)
      group[i] = (static_cast<std::int64_t>(windows[i].trajectory) << 32) + windows[i].transect;
    s = split_by_groups(windows, group, f, config.split.seed, {}, "transect");
  } else if (config.split.method == "trajectory") {
    if (trajectories < 2 && f > 0.0)
      throw ConfigError("/window/split/method: \"trajectory\" holds out whole input files and needs at least two inputs");
    std::set<std::int64_t> forced;
    for (int t : config.split.test_trajectories) {
      if (t >= trajectories)
        throw ConfigError("/window/split/test_trajectories: input " + std::to_string(t) + " does not exist (" +
                          std::to_string(trajectories) + " inputs)");
      forced.insert(t);
    }
    if (static_cast<int>(forced.size()) >= trajectories)
      throw ConfigError("/window/split/test_trajectories: every input is held out; none is left for training");
    std::vector<std::int64_t> group(windows.size());
    for (std::size_t i = 0; i < windows.size(); ++i) group[i] = windows[i].trajectory;
    s = split_by_groups(windows, group, f, config.split.seed, forced, "input file");
  } else {
    throw ConfigError("/window/split/method: unknown method \"" + config.split.method + "\"");
  }
  std::sort(s.train.begin(), s.train.end());
  std::sort(s.test.begin(), s.test.end());
  return s;
}

}  // namespace wavedir::data
