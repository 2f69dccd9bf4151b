#include "wavedir/experiment/sweep_params.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>

#include "wavedir/core/distribution.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/json_text.hpp"
#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/core/rng.hpp"
#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::experiment {

namespace {

using params::Json;
using params::Type;

// The paper's Table II columns, in its order: they lead the plan and the tables.
const std::vector<std::string>& table2_keys() {
  static const std::vector<std::string> keys = {"window.n", "train.model.hidden", "train.model.layers", "train.lr"};
  return keys;
}

std::optional<std::string> check_grid(const Json& v) {
  if (!v.is_object())
    return "must be an object of dotted config keys to lists of values ({\"train.lr\": [0.001, 0.0001]})";
  for (auto it = v.begin(); it != v.end(); ++it)
    if (!it.value().is_array() || it.value().empty()) return "\"" + it.key() + "\": expected a non-empty list of values";
  return std::nullopt;
}

std::optional<std::string> check_sample(const Json& v) {
  if (v.is_null()) return std::nullopt;
  const std::string shape = "must be null (the whole grid) or {\"method\": \"random\", \"trials\": K >= 1, \"seed\": S >= 0}";
  if (!v.is_object()) return shape;
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "method" && it.key() != "trials" && it.key() != "seed")
      return "unknown key \"" + it.key() + "\": " + shape;
  if (v.value("method", Json("random")) != "random") return "method: only \"random\" is available";
  if (!v.contains("trials") || !v["trials"].is_number_integer() || v["trials"].get<long long>() < 1) return shape;
  if (v.contains("seed") && !(v["seed"].is_number_integer() && v["seed"].get<long long>() >= 0)) return shape;
  return std::nullopt;
}

std::optional<std::string> check_space(const Json& v) {
  if (!v.is_object()) return "must be an object of dotted config keys to distributions";
  return std::nullopt;
}

// A metric the table aggregates over seeds that has a better direction.
std::optional<std::string> check_halving_metric(const Json& v) {
  if (!v.is_string()) return "expected a metric key";
  std::vector<std::string> keys;
  for (const auto& m : metrics::metrics_at(metrics::MetricLevel::Seeds))
    if (m.lower_is_better) keys.push_back(m.key);
  const std::string key = v.get<std::string>();
  if (std::find(keys.begin(), keys.end(), key) != keys.end()) return std::nullopt;
  std::string msg = "\"" + key + "\" is not a metric with a better direction";
  const auto near = params::did_you_mean(key, keys);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  std::string list;
  for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
  return msg + "; one of " + list;
}

std::optional<std::string> check_shard(const Json& v) {
  if (!v.is_string()) return "expected \"K/N\"";
  try {
    parse_shard(v.get<std::string>());
  } catch (const ConfigError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

// The grid's size against sweep.max_points, multiplied in floating point so that a grid of
// 10^30 configurations is named, not wrapped around.
std::optional<std::string> check_grid_size(const std::vector<SweepAxis>& grid, std::size_t max_points) {
  double total = 1.0;
  std::string factors;
  for (const auto& axis : grid) {
    total *= static_cast<double>(axis.values.size());
    factors += (factors.empty() ? "" : " x ") + std::to_string(axis.values.size());
  }
  if (total <= static_cast<double>(max_points)) return std::nullopt;
  char count[64];
  std::snprintf(count, sizeof count, total < 1e15 ? "%.0f" : "%.3g", total);
  return "/sweep/grid: " + std::string(count) + " configurations (" + factors + "), more than sweep.max_points = " +
         std::to_string(max_points) + "; shrink the grid, or raise sweep.max_points knowingly (every configuration is planned before the first trial)";
}

int table2_rank(const std::string& key) {
  const auto& keys = table2_keys();
  const auto it = std::find(keys.begin(), keys.end(), key);
  return it == keys.end() ? static_cast<int>(keys.size()) : static_cast<int>(it - keys.begin());
}

std::vector<std::string> declared_keys(const std::vector<const params::Section*>& sections) {
  std::vector<std::string> keys;
  for (const auto* s : sections)
    for (const auto& p : s->params) keys.push_back(s->name + "." + p.name);
  return keys;
}

Json::json_pointer pointer_of(const std::string& dotted) {
  std::string p;
  std::size_t start = 0;
  while (true) {
    const auto dot = dotted.find('.', start);
    p += "/" + dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return Json::json_pointer(p);
}

}  // namespace

const params::SectionBinder<SweepConfig>& sweep_binder() {
  static const auto& binder = params::declare_section<SweepConfig>(
      "sweep",
      "A hyperparameter grid (the paper's Table II): every configuration of `grid` trained once per seed from the "
      "window, train and eval sections, in parallel, resumable and shardable trials",
      [](params::SectionBinder<SweepConfig>& b) {
        // The grid's axes as given; read_sweep_config checks each key and value against the
        // sections a trial starts from and puts them in plan order.
        b.add_custom("grid",
                     "dotted config keys (window.*, train.*, eval.*) to lists of values; every combination is a "
                     "configuration. Keys under window. need the segmented logs (--input)",
                     Type::Json, Json::object(),
                     [](SweepConfig& c, const Json& j) {
                       c.grid.clear();
                       for (auto it = j.begin(); it != j.end(); ++it)
                         c.grid.push_back({it.key(), std::vector<Json>(it.value().begin(), it.value().end())});
                     })
            .check(check_grid);
        b.add("seeds",
              "repeats: each sets train.seed (the split keeps window.split.seed); rows give mean and sample std",
              &SweepConfig::seeds)
            .check(params::check_seed_list);
        b.add_custom("sample",
                     "null: the whole grid; {\"method\": \"random\", \"trials\": K, \"seed\": S}: K configurations "
                     "drawn from the grid without replacement",
                     Type::Json, Json(),
                     [](SweepConfig& c, const Json& j) {
                       if (j.is_null())
                         c.sample.reset();
                       else
                         c.sample = SweepSample{j["trials"].get<int>(), j.value("seed", 0ULL)};
                     })
            .check(check_sample);
        b.add("max_points",
              "the most configurations `grid` may have (the product of its lists' lengths, sampled or not): every one "
              "is "
              "planned before the first trial, so a larger grid is refused at once instead of planned for minutes; "
              "raise "
              "it knowingly",
              &SweepConfig::max_points)
            .range(1, 1000000);
        b.add("jobs", "trials trained at once, each on one thread (--jobs); the results do not depend on it",
              &SweepConfig::jobs)
            .range(1, 256);
        b.add("search",
              "how configurations are chosen: \"grid\" trains every one (of `grid`, or of `sample`) for train.epochs; "
              "\"halving\" trains every one for halving.min_epochs, then only the best 1/halving.eta of them on, "
              "rung by rung, to train.epochs (docs/sweep.md)",
              &SweepConfig::search)
            .choices({"grid", "halving", "random"});
        b.add("space",
              "random search: dotted config keys (as in `grid`) to distributions: {\"uniform\": [a, b]}, "
              "{\"log_uniform\": [a, b]}, {\"normal\": [mean, std]} or {\"choice\": [v, ...]}, each inside the "
              "key's declared range",
              &SweepConfig::space)
            .check(check_space);
        b.add("trials", "random search: how many configurations are drawn from `space`", &SweepConfig::trials)
            .range(1, 1000000);
        b.add("space_seed", "random search: the seed of the draws (configuration i draws from its own stream of it)",
              &SweepConfig::space_seed);
        b.add("halving.min_epochs", "successive halving: the epochs of the first rung (at most train.epochs)",
              &SweepConfig::halving, &SweepHalving::min_epochs)
            .range(1, 100000);
        b.add("halving.eta",
              "successive halving: each rung keeps the best 1/eta of the configurations (at least one) and trains "
              "them eta times as many epochs",
              &SweepConfig::halving, &SweepHalving::eta)
            .range(2, 1000);
        b.add("halving.metric",
              "successive halving: the evaluation metric the configurations are ranked by (the mean over seeds; its "
              "better direction is the metric's own)",
              &SweepConfig::halving, &SweepHalving::metric)
            .check(check_halving_metric);
        b.add("rung",
              "successive halving across jobs: null or 0 runs every rung here; R >= 1 trains only rung R (its shard: "
              "sweep.shard) of the configurations that `wavedir sweep merge --rung R-1` kept in the same --out "
              "(--rung; docs/sweep.md)",
              &SweepConfig::rung)
            .range(0, 1000)
            .omit_when_null();
        b.add_custom("shard",
                     "K/N: run only shard K of N of the trials (balanced by cost; --shard), for cluster job arrays; "
                     "`wavedir sweep merge` combines the shards",
                     Type::String, "1/1",
                     [](SweepConfig& c, const Json& j) {
                       std::tie(c.shard_index, c.shard_count) = parse_shard(j.get<std::string>());
                     })
            .check(check_shard);
      });
  return binder;
}

const params::Section& sweep_section() { return sweep_binder().section(); }

std::pair<int, int> parse_shard(const std::string& text) {
  static const std::regex re("^([0-9]{1,6})/([0-9]{1,6})$");
  std::smatch m;
  if (std::regex_match(text, m, re)) {
    const int k = std::stoi(m[1]), n = std::stoi(m[2]);
    if (n >= 1 && k >= 1 && k <= n) return {k, n};
  }
  throw ConfigError("sweep.shard: \"" + text + "\": expected K/N with 1 <= K <= N (\"2/4\")");
}

SweepConfig read_sweep_config(const Json& given, const std::vector<const params::Section*>& base_sections) {
  SweepConfig c = sweep_binder().read_checked(given, "sweep config");
  std::vector<std::string> errors;
  const bool random = c.search == "random";
  if (c.grid.empty() && !random)
    errors.push_back("/sweep/grid: empty; give the keys to vary ({\"train.lr\": [0.001, 0.0001]})");
  if (random && !c.grid.empty()) errors.push_back("/sweep/grid: random search draws from sweep.space; give no grid");
  if (random && c.sample) errors.push_back("/sweep/sample: random search draws sweep.trials configurations from sweep.space");
  if (random && c.space.empty())
    errors.push_back("/sweep/space: empty; give the keys to draw ({\"train.lr\": {\"log_uniform\": [0.0001, 0.01]}})");
  if (!random && !c.space.empty()) errors.push_back("/sweep/space: only with sweep.search \"random\"");
  const auto known = declared_keys(base_sections);
  // A key a sweep may vary: declared in a base section and not the sweep's own; nullptr after
  // naming the problem.
  const auto variable = [&](const std::string& key, const std::string& at) -> const params::Param* {
    if (key == "train.seed" || key == "train.threads") {
      errors.push_back(at + ": set by the sweep itself (" +
                       std::string(key == "train.seed" ? "the seeds are sweep.seeds" : "each trial runs on one thread") + ")");
      return nullptr;
    }
    const params::Param* p = params::find_param(base_sections, key);
    if (!p) {
      std::string msg = at + ": unknown key \"" + key + "\"";
      const auto near = params::did_you_mean(key, known);
      if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
      errors.push_back(msg + "; a sweep key names a parameter of the window, train or eval section");
    }
    return p;
  };
  const auto section_of = [&](const std::string& key) -> const params::Section* {
    const std::string section_name = key.substr(0, key.find('.'));
    for (const auto* base : base_sections)
      if (base->name == section_name) return base;
    return nullptr;
  };
  if (random) {
    for (auto it = c.space.begin(); it != c.space.end(); ++it) {
      // (Named copies: a lambda may not capture a structured binding in C++17.)
      const std::string key = it.key();
      const Json& spec = it.value();
      const std::string at = "/sweep/space/" + key;
      const params::Param* p = variable(key, at);
      if (!p) continue;
      const params::Section* sec = section_of(key);
      const auto value_problem = [&](const Json& value) {
        Json one = Json::object();
        one[pointer_of(key)] = value;
        const auto problems = params::validate({sec}, one, "sweep.space");
        return problems.empty() ? std::string() : problems.front().message;
      };
      const std::string why = distribution_problem(*p, spec, value_problem, false);
      if (!why.empty())
        errors.push_back(at + ": " + why);
      else
        c.space_draws.push_back({key, spec, *p});
    }
    std::stable_sort(c.space_draws.begin(), c.space_draws.end(), [](const SweepDraw& a, const SweepDraw& b) {
      const int ra = table2_rank(a.key), rb = table2_rank(b.key);
      return ra != rb ? ra < rb : a.key < b.key;
    });
    if (static_cast<std::size_t>(c.trials) > c.max_points)
      errors.push_back("/sweep/trials: " + std::to_string(c.trials) + " configurations, more than sweep.max_points = " +
                       std::to_string(c.max_points));
  }
  for (const SweepAxis& axis : c.grid) {
    const std::string& key = axis.key;
    const std::string at = "/sweep/grid/" + key;
    if (!variable(key, at)) continue;
    const params::Section* sec = section_of(key);
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      const Json& value = axis.values[i];
      Json one = Json::object();
      one[pointer_of(key)] = value;
      for (const auto& q : params::validate({sec}, one, "sweep.grid"))
        errors.push_back(at + "/" + std::to_string(i) + ": " + key + " = " + json_for_message(value) + ": " + q.message);
      if (std::find(axis.values.begin(), axis.values.begin() + static_cast<std::ptrdiff_t>(i), value) !=
          axis.values.begin() + static_cast<std::ptrdiff_t>(i))
        errors.push_back(at + "/" + std::to_string(i) + ": " + key + " = " + json_for_message(value) + " is listed twice");
    }
  }
  std::stable_sort(c.grid.begin(), c.grid.end(), [](const SweepAxis& a, const SweepAxis& b) {
    const int ra = table2_rank(a.key), rb = table2_rank(b.key);
    return ra != rb ? ra < rb : a.key < b.key;
  });
  if (auto too_large = check_grid_size(c.grid, c.max_points)) errors.push_back(*too_large);
  if (!errors.empty()) {
    std::string msg;
    for (const auto& e : errors) msg += (msg.empty() ? "" : "; ") + e;
    throw ConfigError(msg);
  }
  return c;
}

std::vector<int> halving_rungs(const SweepHalving& halving, int epochs) {
  if (halving.min_epochs > epochs)
    throw ConfigError("/sweep/halving/min_epochs: " + std::to_string(halving.min_epochs) + " is above train.epochs = " +
                      std::to_string(epochs) + " (the first rung cannot train longer than the whole training)");
  std::vector<int> rungs;
  for (long long r = halving.min_epochs; r < epochs; r *= halving.eta) rungs.push_back(static_cast<int>(r));
  rungs.push_back(epochs);
  return rungs;
}

std::vector<std::string> varied_keys(const SweepConfig& config) {
  std::vector<std::string> keys;
  for (const auto& axis : config.grid) keys.push_back(axis.key);
  for (const auto& draw : config.space_draws) keys.push_back(draw.key);
  return keys;
}

std::vector<std::size_t> sweep_indices(const SweepConfig& config) {
  if (config.search == "random") {
    std::vector<std::size_t> all(static_cast<std::size_t>(config.trials));
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
  }
  if (auto too_large = check_grid_size(config.grid, config.max_points)) throw ConfigError(*too_large);
  std::size_t total = 1;
  for (const auto& axis : config.grid) total *= axis.values.size();
  std::vector<std::size_t> chosen(total);
  for (std::size_t i = 0; i < total; ++i) chosen[i] = i;
  if (config.sample) {
    const auto k = static_cast<std::size_t>(config.sample->trials);
    if (k > total)
      throw ConfigError("/sweep/sample/trials: " + std::to_string(k) + " configurations asked from a grid of " +
                        std::to_string(total));
    Rng rng(config.sample->seed);
    rng.shuffle(chosen);
    chosen.resize(k);
    std::sort(chosen.begin(), chosen.end());
  }
  return chosen;
}

SweepPoint sweep_point(const SweepConfig& config, std::size_t index) {
  SweepPoint point;
  point.index = index;
  if (config.search == "random") {
    Rng rng = Rng::derived(config.space_seed, index);
    for (const auto& draw : config.space_draws) point.params[draw.key] = draw_value(draw.distribution, draw.param, rng);
    return point;
  }
  std::size_t rest = index;
  // The last axis varies fastest.
  for (std::size_t a = config.grid.size(); a-- > 0;) {
    const auto& axis = config.grid[a];
    point.params[axis.key] = axis.values[rest % axis.values.size()];
    rest /= axis.values.size();
  }
  return point;
}

std::vector<SweepPoint> sweep_points(const SweepConfig& config) {
  std::vector<SweepPoint> out;
  for (const std::size_t index : sweep_indices(config)) {
    if (out.size() % 4096 == 0) throw_if_interrupted();
    out.push_back(sweep_point(config, index));
  }
  return out;
}

Json apply_point(const Json& base, const SweepPoint& point) {
  Json out = base;
  for (auto it = point.params.begin(); it != point.params.end(); ++it) out[pointer_of(it.key())] = it.value();
  return out;
}

}  // namespace wavedir::experiment
