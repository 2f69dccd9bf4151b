#include "wavedir/train/predictor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/position.hpp"
#include "wavedir/data/robust.hpp"
#include "wavedir/data/stream_rate.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/models/lstm_model.hpp"

namespace wavedir::train {

const char* reset_reason_name(ResetReason reason) {
  switch (reason) {
    case ResetReason::Unreadable: return "unreadable";
    case ResetReason::NonFinite: return "non_finite";
    case ResetReason::OutOfBounds: return "out_of_bounds";
    case ResetReason::TimeOrder: return "time_order";
    case ResetReason::Spike: return "spike";
    case ResetReason::Gap: return "gap";
    case ResetReason::Stationary: return "stationary";
  }
  return "unknown";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// As metrics' smoothing: a sample exactly window_s old leaves the window despite rounding.
constexpr double kTimeTolerance = 1e-6;
constexpr double kMinResultant = 1e-9;

// A FIFO whose storage doubles when full and is reused after that: trailing time windows
// allocate only while they widen.
template <typename T>
class Fifo {
 public:
  void push_back(const T& v) {
    if (size_ == buf_.size()) grow();
    buf_[(head_ + size_) & (buf_.size() - 1)] = v;
    ++size_;
  }
  void pop_front() {
    head_ = (head_ + 1) & (buf_.size() - 1);
    --size_;
  }
  const T& front() const { return buf_[head_]; }
  const T& operator[](std::size_t i) const { return buf_[(head_ + i) & (buf_.size() - 1)]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { head_ = size_ = 0; }

 private:
  void grow() {
    std::vector<T> next(buf_.empty() ? 16 : 2 * buf_.size());
    for (std::size_t i = 0; i < size_; ++i) next[i] = (*this)[i];
    buf_.swap(next);
    head_ = 0;
  }
  std::vector<T> buf_;
  std::size_t head_ = 0, size_ = 0;
};

int index_of(const std::vector<std::string>& cols, const std::string& name) {
  const auto it = std::find(cols.begin(), cols.end(), name);
  return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
}

const nlohmann::json& section(const models::CheckpointMeta& meta, const std::string& key, const std::string& source) {
  const auto it = meta.json_sections.find(key);
  if (it == meta.json_sections.end())
    throw DataError(source + ": checkpoint metadata '" + key + "' missing (not written by wavedir train?)");
  return it->second;
}

template <typename V>
const V& required(const std::optional<V>& v, const std::string& key, const std::string& source) {
  if (!v) throw DataError(source + ": checkpoint metadata '" + key + "' missing (not written by wavedir train?)");
  return *v;
}

// How one feature is computed from a row's values.
enum class Source { Column, Sin, Cos, Speed, Quat };
struct FeatureSource {
  Source kind = Source::Column;
  int column = -1;  // the column read (the angle for Sin/Cos, the component for Quat)
  int quat = -1;    // 0..3 for Quat
};

}  // namespace

struct Predictor::Impl {
  models::Checkpoint ckpt;
  models::LstmModel<float>* lstm = nullptr;  // the projection-reusing path, when the model is an LSTM
  PredictorConfig config;
  data::CleanConfig clean;
  data::SegmentConfig segment;
  std::string source;
  int n = 0;
  std::size_t F = 0, steps = 0, G = 0;  // G = 4H for the LSTM
  double rate = 0.0, max_step = 0.0;
  std::vector<std::string> features;
  std::vector<double> mean, inv_std;
  int alt = -1;  // index of the `alt` feature (window-demeaned), or -1
  std::vector<FeatureSource> sources;
  int t_col = -1, yaw_col = -1, roll_col = -1, pitch_col = -1, vn_col = -1, ve_col = -1, truth_col = -1;
  int lat_col = -1, lon_col = -1;  // both or neither
  std::vector<std::string> position_columns;
  int quat_cols[4] = {-1, -1, -1, -1};
  bool has_quat = false;
  struct Bound {
    int col;
    double lo, hi;
  };
  std::vector<Bound> bounds;
  std::vector<int> spike_cols;
  std::size_t width = 0;  // values per input row

  // Cleaning state.
  std::optional<data::StreamRateCheck> rate_check;  // the stream's rate against the model's
  double last_valid_t = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> spike_ring;  // [channel][2h] the previous non-spike rows, circular
  std::size_t spike_count = 0, spike_pos = 0;
  bool last_was_spike = false;
  std::vector<double> neighbours, scratch;
  struct Vel {
    double t, vn, ve;
  };
  Fifo<Vel> stat_hist;
  double vn_sum = 0.0, ve_sum = 0.0;
  double slow_since = kNaN;  // time the current slow run began (trailing average below the threshold)
  bool stationary = false;
  double prev_quat[4] = {1.0, 0.0, 0.0, 0.0};
  bool have_quat = false;

  // Position of the last accepted row (it survives resets: the track goes on).
  bool have_position = false;
  double lat0 = 0.0, lon0 = 0.0;                      // the first accepted row's fix
  double pos_t = 0.0, pos_vn = 0.0, pos_ve = 0.0;     // the last accepted row's time and velocity
  double pos_north = 0.0, pos_east = 0.0, pos_lat = kNaN, pos_lon = kNaN;

  // The window ring: the last n accepted rows (slot = seq % n).
  std::int64_t count = 0;  // rows in the current window run
  std::vector<double> r_time, r_yaw, r_cos_yaw, r_sin_yaw, r_truth, r_alt;
  std::vector<char> r_fast;
  std::vector<float> r_z;     // [n][F]
  std::vector<float> r_proj;  // [n][4H] for the LSTM
  std::vector<double> feat;   // one row's features
  struct Speed {
    double t, v;
  };
  Fifo<Speed> speed_hist;
  double speed_sum = 0.0;

  // Model work.
  std::vector<const float*> proj_ptrs;
  std::vector<float> alt_z, window, out;
  Estimate est;
  bool have_estimate = false;

  // Smoothing of the steady estimates within a run.
  struct Dir {
    double t, rad;
  };
  Fifo<Dir> smooth_hist;
  CircularMean smooth;
  std::int64_t run = -1;
  bool run_open = false;

  // Resets.
  std::function<void(const ResetEvent&)> handler;
  std::map<std::string, std::int64_t> dropped;
  std::int64_t resets = 0;
  bool quiet = false;  // a reset was reported since the last accepted row

  Impl(models::Checkpoint c, const std::vector<std::string>& columns, const std::string& src, PredictorConfig cfg)
      : ckpt(std::move(c)), config(cfg), source(src) {
    const auto& meta = ckpt.meta;
    n = required(meta.n, "n", source);
    rate = required(meta.rate_hz, "rate_hz", source);
    rate_check.emplace(rate);
    features = required(meta.feature_names, "feature_names", source);
    const auto& info = section(meta, "windows_info", source);
    const int version = info.is_object() && info.contains("feature_definition_version") &&
                                info.at("feature_definition_version").is_number_integer()
                            ? info.at("feature_definition_version").get<int>()
                            : 1;
    if (version != data::kFeatureDefinitionVersion)
      throw DataError(source + ": the model was trained on features of definition version " + std::to_string(version) +
                      ", this build computes version " + std::to_string(data::kFeatureDefinitionVersion) +
                      " (version 1 looked ahead of the window): window and train again with this build");
    const auto& stats = section(meta, "standardization", source);
    if (stats.value("mode", "train") != "train")
      throw DataError(source + ": the model was standardized per split (statistics over the whole log, which a stream "
                               "does not have): train with window.standardize = \"train\" to predict on a stream");
    mean = stats.at("mean").get<std::vector<double>>();
    const auto sd = stats.at("std").get<std::vector<double>>();
    if (mean.size() != features.size() || sd.size() != features.size())
      throw DataError(source + ": checkpoint metadata 'standardization' does not hold one mean and std per feature");
    for (double s : sd) inv_std.push_back(1.0 / s);
    clean = data::clean_config_from_json(params::with_defaults(data::clean_section(), section(meta, "clean_config", source)));
    segment = data::segment_config_from_json(
        params::with_defaults(data::segment_section(), section(meta, "segment_config", source)));
    const auto& win_json = section(meta, "window_config", source);
    const auto win = data::window_config_from_json(
        params::with_defaults(data::window_section(), win_json.is_object() ? win_json : nlohmann::json::object()));
    // Windows never cross a time step longer than this (as the window and clean stages).
    max_step = std::min(win.gap_factor / rate, clean.gap_s);
    if (n < 2) throw DataError(source + ": checkpoint n = " + std::to_string(n) + " (at least 2 expected)");
    F = features.size();
    steps = static_cast<std::size_t>(n - 1);
    if (ckpt.model->features() != static_cast<nn::Index>(F) || ckpt.model->steps() != static_cast<nn::Index>(steps))
      throw DataError(source + ": the model's input shape differs from its metadata's n and features");
    ckpt.model->set_training(false);
    lstm = dynamic_cast<models::LstmModel<float>*>(ckpt.model.get());

    bind_columns(columns);
    const std::size_t slots = static_cast<std::size_t>(n);
    r_time.resize(slots);
    r_yaw.resize(slots);
    r_cos_yaw.resize(slots);
    r_sin_yaw.resize(slots);
    r_truth.resize(slots);
    r_alt.resize(slots);
    r_fast.resize(slots);
    r_z.resize(slots * F);
    feat.resize(F);
    if (lstm) {
      G = static_cast<std::size_t>(4 * lstm->hidden());
      r_proj.resize(slots * G);
      proj_ptrs.resize(steps);
      alt_z.resize(steps);
    } else {
      window.resize(steps * F);
    }
    out.resize(2);
    const std::size_t h2 = 2 * static_cast<std::size_t>(clean.spike_half_window);  // the previous 2h rows
    spike_ring.assign(spike_cols.size(), std::vector<double>(h2));
    neighbours.resize(h2);
    scratch.resize(h2);
    for (const char* r : {"unreadable", "non_finite", "out_of_bounds", "time_order", "spike", "gap", "stationary"})
      dropped[r] = 0;
  }

  void bind_columns(const std::vector<std::string>& columns) {
    width = columns.size();
    auto need = [&](const std::string& name) {
      const int c = index_of(columns, name);
      if (c < 0) throw DataError(source + ": the input has no column '" + name + "', which the model needs");
      return c;
    };
    t_col = need("time");
    yaw_col = need("yaw");
    roll_col = need("roll");
    pitch_col = need("pitch");
    vn_col = need("north_vel");
    ve_col = need("east_vel");
    truth_col = index_of(columns, "wave_dir_deg");
    lat_col = index_of(columns, "lat");
    lon_col = index_of(columns, "lon");
    if (lat_col < 0 || lon_col < 0) lat_col = lon_col = -1;
    position_columns = lat_col >= 0 ? std::vector<std::string>{"lat", "lon"} : std::vector<std::string>{"north_m", "east_m"};
    const char* quat[] = {"w_quat", "x_quat", "y_quat", "z_quat"};
    has_quat = true;
    for (int j = 0; j < 4; ++j) {
      quat_cols[j] = index_of(columns, quat[j]);
      has_quat = has_quat && quat_cols[j] >= 0;
    }
    for (std::size_t f = 0; f < features.size(); ++f) {
      const std::string& name = features[f];
      FeatureSource s;
      const auto angle = [&](const std::string& base) { return name == base + "_sine" || name == base + "_cosine"; };
      if (name == "speed") {
        s.kind = Source::Speed;
      } else if (angle("yaw") || angle("roll") || angle("pitch")) {
        // Derived from the angle, as clean derives them (a cleaned input's columns are not trusted).
        const std::string base = name.substr(0, name.find('_'));
        s.kind = name.size() > 5 && name.compare(name.size() - 5, 5, "_sine") == 0 ? Source::Sin : Source::Cos;
        s.column = need(base);
      } else if (has_quat && (name == "w_quat" || name == "x_quat" || name == "y_quat" || name == "z_quat")) {
        s.kind = Source::Quat;
        s.quat = name == "w_quat" ? 0 : name == "x_quat" ? 1 : name == "y_quat" ? 2 : 3;
      } else {
        s.column = need(name);
      }
      if (name == "alt") alt = static_cast<int>(f);
      sources.push_back(s);
    }
    for (const auto& [name, range] : clean.bounds) {
      const int c = index_of(columns, name);
      if (c >= 0) bounds.push_back({c, range.first, range.second});
    }
    for (const auto& name : clean.spike_channels) {
      const int c = index_of(columns, name);
      if (c >= 0) spike_cols.push_back(c);
    }
  }

  // A dropped row or a gap: the window and the smoothing run restart; reported once per stretch.
  void reset(ResetReason reason, double t, const std::string& message, bool drop_row) {
    if (drop_row) ++dropped[reset_reason_name(reason)];
    count = 0;
    speed_hist.clear();
    speed_sum = 0.0;
    close_run();
    if (quiet) return;
    quiet = true;
    ++resets;
    if (handler) handler({reason, t, message});
  }

  void close_run() {
    run_open = false;
    smooth_hist.clear();
    smooth = CircularMean();
  }

  std::string at(double t) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.3f s", t);
    return buf;
  }

  const Estimate* push(const double* row) {
    have_estimate = false;
    const double t = row[t_col];
    // Per-row checks, in clean's order.
    for (std::size_t c = 0; c < width; ++c) {
      if (!std::isfinite(row[c])) {
        reset(ResetReason::NonFinite, t, "row at " + at(t) + " has a non-finite value; window restarted", true);
        return nullptr;
      }
    }
    for (const auto& b : bounds) {
      if (row[b.col] < b.lo || row[b.col] > b.hi) {
        reset(ResetReason::OutOfBounds, t, "row at " + at(t) + " has a value out of bounds; window restarted", true);
        return nullptr;
      }
    }
    if (t <= last_valid_t) {
      reset(ResetReason::TimeOrder, t, "row at " + at(t) + " does not advance in time; window restarted", true);
      return nullptr;
    }
    if (auto wrong = rate_check->observe(t - last_valid_t))
      throw DataError(config.input_name + ": " + *wrong + "; resample the log to the model's rate or use a model trained at its rate");
    const bool gap = t - last_valid_t > max_step;
    last_valid_t = t;
    // Spike test on trailing rows only: Hampel's rule against the previous 2h rows, with the
    // robust scale floored by their range as well as by spike.min_scale. A centred window
    // sees a smooth signal on both sides; a trailing one lags it, and where a low-noise channel
    // (the magnetometer in a turn) leaves a plateau its MAD alone would call every row a spike.
    const std::size_t h2 = neighbours.size();
    bool spike = false;
    if (spike_count >= 2) {
      for (std::size_t k = 0; k < spike_cols.size() && !spike; ++k) {
        double lo = spike_ring[k][0], hi = lo;
        for (std::size_t j = 0; j < spike_count; ++j) {
          neighbours[j] = spike_ring[k][j];
          lo = std::min(lo, neighbours[j]);
          hi = std::max(hi, neighbours[j]);
        }
        const double med = data::median_inplace(neighbours.data(), spike_count);
        for (std::size_t j = 0; j < spike_count; ++j) scratch[j] = std::abs(spike_ring[k][j] - med);
        const double mad = data::median_inplace(scratch.data(), spike_count);
        const double scale = std::max({1.4826 * mad, clean.spike_min_scale, hi - lo});
        spike = std::abs(row[spike_cols[k]] - med) > clean.spike_threshold * scale;
      }
    }
    // An isolated outlier is a spike; a second in a row is a new level (the reference lags a
    // signal that moved on), so the reference restarts from it instead of refusing every row.
    if (spike && last_was_spike) {
      spike = false;
      spike_count = spike_pos = 0;
    }
    last_was_spike = spike;
    if (!spike) {  // a spike stays out of the reference rows
      for (std::size_t k = 0; k < spike_cols.size(); ++k) spike_ring[k][spike_pos] = row[spike_cols[k]];
      spike_pos = (spike_pos + 1) % h2;
      spike_count = std::min(spike_count + 1, h2);
    }
    // Stationary: the trailing average of the horizontal velocity vector over the stationary
    // window stays below the threshold for the minimum duration.
    stat_hist.push_back({t, row[vn_col], row[ve_col]});
    vn_sum += row[vn_col];
    ve_sum += row[ve_col];
    while (stat_hist.front().t <= t - clean.stationary_window_s) {
      vn_sum -= stat_hist.front().vn;
      ve_sum -= stat_hist.front().ve;
      stat_hist.pop_front();
    }
    const double m = static_cast<double>(stat_hist.size());
    const bool slow = std::hypot(vn_sum / m, ve_sum / m) < clean.stationary_speed;
    if (!slow) {
      slow_since = kNaN;
      stationary = false;
    } else if (std::isnan(slow_since)) {
      slow_since = t;
    }
    if (slow && !stationary && t - slow_since >= clean.stationary_min_duration_s) stationary = true;
    if (stationary) {
      reset(ResetReason::Stationary, t, "stationary from " + at(slow_since) + " (mean speed below " +
                                            std::to_string(clean.stationary_speed) + " m/s); window restarted",
            true);
      return nullptr;
    }
    if (spike) {
      reset(ResetReason::Spike, t, "row at " + at(t) + " is a spike; window restarted", true);
      return nullptr;
    }
    if (gap && count > 0) reset(ResetReason::Gap, t, "gap of " + std::to_string(t - r_time[slot(count - 1)]) +
                                                         " s before " + at(t) + "; window restarted",
                                false);
    accept(row, t);
    return have_estimate ? &est : nullptr;
  }

  std::size_t slot(std::int64_t i) const { return static_cast<std::size_t>(i % n); }

  // The accepted row's position: its fix and the offset from the first one, or the velocity's
  // trapezoid integral from the previous accepted row.
  void track(const double* row, double t) {
    const double vn = row[vn_col], ve = row[ve_col];
    if (lat_col >= 0) {
      pos_lat = row[lat_col];
      pos_lon = row[lon_col];
      if (!have_position) {
        lat0 = pos_lat;
        lon0 = pos_lon;
      }
      const auto p = data::offset_from_fix(lat0, lon0, pos_lat, pos_lon);
      pos_north = p.north_m;
      pos_east = p.east_m;
    } else if (have_position) {
      const double dt = t - pos_t;
      pos_north += 0.5 * (pos_vn + vn) * dt;
      pos_east += 0.5 * (pos_ve + ve) * dt;
    }
    have_position = true;
    pos_t = t;
    pos_vn = vn;
    pos_ve = ve;
  }

  void accept(const double* row, double t) {
    quiet = false;
    track(row, t);
    // Quaternion continuity, as clean: q and -q are one rotation.
    double q[4] = {0, 0, 0, 0};
    if (has_quat) {
      double dot = 0.0;
      for (int j = 0; j < 4; ++j) dot += row[quat_cols[j]] * prev_quat[j];
      const bool flip = have_quat && dot < 0.0;
      for (int j = 0; j < 4; ++j) q[j] = prev_quat[j] = flip ? -row[quat_cols[j]] : row[quat_cols[j]];
      have_quat = true;
    }
    const std::size_t s = slot(count);
    float* z = r_z.data() + s * F;
    for (std::size_t f = 0; f < F; ++f) {
      const auto& src = sources[f];
      double x = 0.0;
      switch (src.kind) {
        case Source::Column: x = row[src.column]; break;
        case Source::Sin: x = std::sin(row[src.column]); break;
        case Source::Cos: x = std::cos(row[src.column]); break;
        case Source::Speed: x = std::hypot(row[vn_col], row[ve_col]); break;
        case Source::Quat: x = q[src.quat]; break;
      }
      feat[f] = x;
      z[f] = static_cast<float>((x - mean[f]) * inv_std[f]);
    }
    r_time[s] = t;
    r_yaw[s] = row[yaw_col];
    r_cos_yaw[s] = std::cos(row[yaw_col]);  // once per row, for the steady test of n windows
    r_sin_yaw[s] = std::sin(row[yaw_col]);
    r_truth[s] = truth_col >= 0 ? deg_to_rad(row[truth_col]) : kNaN;
    if (alt >= 0) {
      r_alt[s] = feat[static_cast<std::size_t>(alt)];
      z[alt] = 0.0f;  // set per window (the deviation from the window's mean)
    }
    // Trailing average speed, for the steady test (segment's rule).
    const double v = std::hypot(row[vn_col], row[ve_col]);
    speed_hist.push_back({t, v});
    speed_sum += v;
    while (speed_hist.front().t <= t - segment.speed_window_s) {
      speed_sum -= speed_hist.front().v;
      speed_hist.pop_front();
    }
    r_fast[s] = speed_sum / static_cast<double>(speed_hist.size()) > segment.speed_mps;
    // The row's input projection, once: it serves every window it is an input row of.
    if (lstm) lstm->project_row(z, r_proj.data() + s * G);
    ++count;
    if (count >= n) estimate();
  }

  // Rows t-n+1 ... t-1 are the window's inputs, row t (the newest) its target.
  void estimate() {
    const std::int64_t first = count - n;
    const std::size_t target = slot(count - 1);
    double alt_mean = 0.0;
    if (alt >= 0) {
      for (std::size_t k = 0; k < steps; ++k) alt_mean += r_alt[slot(first + static_cast<std::int64_t>(k))];
      alt_mean /= static_cast<double>(steps);
    }
    const auto a = static_cast<std::size_t>(alt);
    if (lstm) {
      for (std::size_t k = 0; k < steps; ++k) {
        const std::size_t s = slot(first + static_cast<std::int64_t>(k));
        proj_ptrs[k] = r_proj.data() + s * G;
        if (alt >= 0) alt_z[k] = static_cast<float>((r_alt[s] - alt_mean - mean[a]) * inv_std[a]);
      }
      lstm->forward_projected(proj_ptrs.data(), alt, alt >= 0 ? alt_z.data() : nullptr, out.data());
    } else {
      fill_window(window);
      ckpt.model->forward_single(window.data(), out.data());
    }
    est.time = r_time[target];
    est.yaw = r_yaw[target];
    est.wave_dir_true = r_truth[target];
    est.lat = pos_lat;  // the target row is the row just accepted
    est.lon = pos_lon;
    est.north_m = pos_north;
    est.east_m = pos_east;
    est.cos_pred = out[0];
    est.sin_pred = out[1];
    est.wave_dir_pred_deg = absolute_direction_deg(est.yaw, std::atan2(est.sin_pred, est.cos_pred));
    // Steady: every row of the window moving, every yaw near the window's circular mean.
    double c = 0.0, sn = 0.0;
    bool fast = true;
    for (std::int64_t i = first; i < count; ++i) {
      c += r_cos_yaw[slot(i)];
      sn += r_sin_yaw[slot(i)];
      fast = fast && r_fast[slot(i)];
    }
    bool steady = fast;
    // |wrap(yaw - mean)| <= tol  <=>  cos(yaw - mean) >= cos(tol), with no trigonometry per row.
    const double R = std::hypot(c, sn), cos_tol = std::cos(deg_to_rad(segment.heading_tolerance_deg));
    if (R > 0.0) {
      const double mc = c / R, ms = sn / R;
      for (std::int64_t i = first; i < count && steady; ++i)
        steady = r_cos_yaw[slot(i)] * mc + r_sin_yaw[slot(i)] * ms >= cos_tol;
    } else {
      steady = false;
    }
    est.steady = steady;
    smooth_step();
    have_estimate = true;
  }

  void smooth_step() {
    est.wave_dir_smooth_deg = kNaN;
    if (!est.steady) {
      close_run();
      est.run = -1;
      return;
    }
    if (!run_open) {
      run_open = true;
      ++run;
    }
    est.run = run;
    if (!(config.smooth_s > 0.0)) return;
    const double rad = deg_to_rad(est.wave_dir_pred_deg);
    smooth_hist.push_back({est.time, rad});
    smooth.add(rad);
    while (smooth_hist.size() > 1 && est.time - smooth_hist.front().t >= config.smooth_s - kTimeTolerance) {
      smooth.remove(smooth_hist.front().rad);
      smooth_hist.pop_front();
    }
    est.wave_dir_smooth_deg =
        smooth.resultant_length() < kMinResultant ? est.wave_dir_pred_deg : wrap360(rad_to_deg(smooth.mean()));
  }

  void fill_window(std::vector<float>& w) const {
    const std::int64_t first = count - n;
    double alt_mean = 0.0;
    if (alt >= 0) {
      for (std::size_t k = 0; k < steps; ++k) alt_mean += r_alt[slot(first + static_cast<std::int64_t>(k))];
      alt_mean /= static_cast<double>(steps);
    }
    for (std::size_t k = 0; k < steps; ++k) {
      const std::size_t s = slot(first + static_cast<std::int64_t>(k));
      std::copy_n(r_z.data() + s * F, F, w.data() + k * F);
      if (alt >= 0) {
        const auto a = static_cast<std::size_t>(alt);
        w[k * F + a] = static_cast<float>((r_alt[s] - alt_mean - mean[a]) * inv_std[a]);
      }
    }
  }
};

Predictor::Predictor(models::Checkpoint checkpoint, const std::vector<std::string>& columns, const std::string& source,
                     PredictorConfig config)
    : impl_(std::make_unique<Impl>(std::move(checkpoint), columns, source, config)) {}
Predictor::~Predictor() = default;
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;

const Estimate* Predictor::push(const double* row) { return impl_->push(row); }

void Predictor::push_unreadable(const std::string& why) {
  impl_->have_estimate = false;
  impl_->reset(ResetReason::Unreadable, kNaN, why + "; window restarted", true);
}

void Predictor::set_reset_handler(std::function<void(const ResetEvent&)> handler) { impl_->handler = std::move(handler); }
const std::map<std::string, std::int64_t>& Predictor::dropped() const { return impl_->dropped; }
std::int64_t Predictor::resets() const { return impl_->resets; }
const std::vector<std::string>& Predictor::position_columns() const { return impl_->position_columns; }
int Predictor::n() const { return impl_->n; }
double Predictor::rate_hz() const { return impl_->rate; }
double Predictor::max_step_s() const { return impl_->max_step; }
const std::vector<std::string>& Predictor::feature_names() const { return impl_->features; }
const models::Model<float>& Predictor::model() const { return *impl_->ckpt.model; }

std::vector<float> Predictor::last_window() const {
  std::vector<float> w;
  if (!impl_->have_estimate) return w;
  w.resize(impl_->steps * impl_->F);
  impl_->fill_window(w);
  return w;
}

}  // namespace wavedir::train
