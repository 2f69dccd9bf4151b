#include "wavedir/data/clean.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/data/clean_causal.hpp"
#include "wavedir/data/clean_columns.hpp"
#include "wavedir/data/deployment.hpp"
#include "wavedir/data/pending_rows.hpp"
#include "wavedir/data/robust.hpp"
#include "wavedir/data/row_ring.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/io/log_reader.hpp"

namespace wavedir::data {

namespace {

// The streaming pipeline. Rows that pass the per-row checks enter a ring; a row is judged once
// the ring holds its look-ahead (spike neighbours, half the speed window). Judged slow rows are
// written ahead into held-back rows (PendingRows: bounded memory, however long the run) until
// the run is long enough to be stationary (the held rows are forgotten and the output state
// goes back to the run's start) or ends (they go to the output).
class Cleaner {
 public:
  // `span`: what clean.deployment found in a displacement record (nullopt: not tested).
  Cleaner(io::LogReader& reader, const std::string& output, const CleanConfig& config, std::optional<DeployedSpan> span)
      : reader_(reader), config_(config), in_cols_(reader.columns()), pending_(output), span_(std::move(span)) {
    displacement_ = is_displacement_record(in_cols_);
    result_.displacement = displacement_;
    const std::vector<const char*> vehicle = {"time", "roll", "pitch", "yaw", "north_vel", "east_vel"};
    const std::vector<const char*> buoy = {"time", "disp_up", "disp_north", "disp_east"};
    for (const char* name : displacement_ ? buoy : vehicle) {
      if (column_index(in_cols_, name) < 0)
        throw DataError(located(reader.path(), 1, 0, std::string("missing column '") + name + "'"));
    }
    t_col_ = column_index(in_cols_, "time");
    roll_col_ = column_index(in_cols_, "roll");
    pitch_col_ = column_index(in_cols_, "pitch");
    yaw_col_ = column_index(in_cols_, "yaw");
    vn_col_ = column_index(in_cols_, "north_vel");
    ve_col_ = column_index(in_cols_, "east_vel");
    disp_[0] = column_index(in_cols_, "disp_up");
    disp_[1] = column_index(in_cols_, "disp_north");
    disp_[2] = column_index(in_cols_, "disp_east");
    cols_ = resolve_clean_columns(in_cols_, config);
    for (const auto& name : cols_.spike_missing)
      spdlog::warn("{}: spike channel '{}' is not in the log; not tested", reader.path(), name);
    if (displacement_ && !config.jump.max_accel_mps2 && !config.deployment.on())
      spdlog::warn("{}: a wave buoy's displacement record, cleaned without the buoy rules (clean.jump, clean.deployment "
                   "are off): deployment, recovery and jumps stay in; clean it with --config configs/clean/buoy.json "
                   "(docs/formats.md)",
                   reader.path());
    if (!displacement_ && (config.jump.max_accel_mps2 || config.deployment.on()))
      spdlog::warn("{}: clean.jump and clean.deployment test a wave buoy's displacement record; this log is a vehicle's "
                   "(it has roll, pitch, yaw, north_vel, east_vel): not tested",
                   reader.path());
    // Output: the input's columns (less any derived columns it already had) + the derived ones:
    // of a displacement record, the piece alone (it has no Euler angles).
    static const std::vector<std::string> piece_only = {"piece"};
    const auto& added = displacement_ ? piece_only : clean_added_columns();
    for (std::size_t c = 0; c < in_cols_.size(); ++c) {
      if (column_index(added, in_cols_[c]) < 0) {
        out_header_.push_back(in_cols_[c]);
        passthrough_.push_back(static_cast<int>(c));
      }
    }
    verbatim_ = passthrough_.size() == in_cols_.size();
    // Rows going out verbatim need only the values the rules read: the other cells are checked,
    // not converted (a row re-formatted for a quaternion flip converts them from its text).
    if (verbatim_ && reader_.use_only(columns_read(in_cols_, cols_))) used_ = columns_read(in_cols_, cols_);
    for (const auto& name : added) out_header_.push_back(name);
    writer_ = std::make_unique<io::CsvWriter>(output, out_header_);
    // Ring rows: the input row, then its spike flag.
    width_ = in_cols_.size() + kExtra;
    ring_ = std::make_unique<RowRing>(width_);
    spike_windows_.assign(cols_.spike.size(), SortedWindow(2 * static_cast<std::size_t>(config.spike.half_window) + 1));
    out_row_.resize(out_header_.size());
    for (const auto& reason : result_.reasons()) result_.dropped[reason] = 0;
  }

  CleanResult run() {
    std::vector<double> row;
    // The span of the input's finite times: a log written backwards still has a positive length.
    double first_t = std::numeric_limits<double>::quiet_NaN(), last_t = first_t;
    while (reader_.next(row)) {
      if ((result_.rows_in & 0x3fff) == 0) throw_if_interrupted();
      ++result_.rows_in;
      const double t = row[t_col_];
      if (std::isfinite(t)) {
        first_t = std::isnan(first_t) ? t : std::min(first_t, t);
        last_t = std::isnan(last_t) ? t : std::max(last_t, t);
      }
      if (const char* reason = per_row_reason(row)) {
        drop(reason);
        continue;
      }
      before_last_accepted_t_ = last_accepted_t_;
      last_accepted_t_ = t;
      // Outside a displacement record's deployed span: dropped before any window sees it.
      last_accepted_in_ring_ = false;
      if (span_) {
        if (const char* reason = span_->reason(t)) {
          drop(reason);
          continue;
        }
      }
      last_accepted_in_ring_ = true;
      row.resize(width_);
      row[in_cols_.size() + kSpike] = 0.0;
      // Unchanged values pass through verbatim when the source offers its text: no re-formatting.
      const std::string_view text = verbatim_ ? reader_.row_text() : std::string_view();
      if (verbatim_ && !text.empty()) {
        ring_->push(row.data(), text);
      } else {
        if (!used_.empty()) throw std::logic_error("clean: a row without its text from a source that left values out");
        verbatim_ = false;
        ring_->push(row.data());
      }
      judge_ready(false);
    }
    // A header and nothing else is an empty export, not an empty log: say so here rather than
    // leave segment or window to fail on an empty file later.
    if (result_.rows_in == 0) throw DataError(located(reader_.path(), 0, 0, "no data rows: the file holds only its header"));
    judge_ready(true);
    finish_run();
    if (!std::isnan(first_t)) result_.duration_in_s = last_t - first_t;
    result_.duration_out_s = out_.duration_s;
    if (out_.written > 0) result_.duration_out_s += out_.piece_end_t - out_.piece_start_t;
    result_.rows_out = out_.written;
    result_.pieces = out_.pieces;
    if (displacement_) {
      result_.kept_from = kept_from_;
      result_.kept_to = out_.last_written_t;
      if (span_) result_.deployment = span_->to_json();
      spdlog::info("{}: {}", reader_.path(), result_.displacement_summary());
    }
    if (!result_.time_order_lines.empty()) {
      std::string lines;
      for (auto l : result_.time_order_lines) lines += (lines.empty() ? "" : ", ") + std::to_string(l);
      spdlog::warn("{}: {} rows whose time does not advance were dropped (first at lines {})", reader_.path(),
                   result_.dropped["time_order"], lines);
    }
    check_kept_enough();
    throw_if_interrupted();  // the last chance before the output exists
    writer_->commit();
    return result_;
  }

 private:
  enum { kSpike = 0, kExtra = 1 };
  const char* per_row_reason(const std::vector<double>& row) {
    for (double v : row) {
      if (!std::isfinite(v)) return "non_finite";
    }
    if (cols_.outside_bounds(row.data())) return "out_of_bounds";
    if (row[t_col_] <= last_accepted_t_ && !take_back_time_outlier(row[t_col_])) {
      if (result_.time_order_lines.size() < 10) result_.time_order_lines.push_back(reader_.line());
      return "time_order";
    }
    return nullptr;
  }

  // A row that goes back in time right after a jump forward, to a time after the row before
  // the jump: the jump was one bad timestamp (an isolated outlier in time), not the log's new
  // time, so every row after it would otherwise be dropped as not advancing. The jumped row,
  // not judged yet, is taken back and counted as a spike; true when it was.
  bool take_back_time_outlier(double t) {
    if (!std::isfinite(before_last_accepted_t_) || !(t > before_last_accepted_t_) ||
        !(last_accepted_t_ - before_last_accepted_t_ > config_.gap_s))
      return false;
    if (!last_accepted_in_ring_) {  // dropped outside the deployed span, and counted there
      last_accepted_t_ = before_last_accepted_t_;
      before_last_accepted_t_ = -std::numeric_limits<double>::infinity();
      last_accepted_in_ring_ = true;
      return true;
    }
    const std::int64_t newest = ring_->end_seq() - 1;
    if (ring_->empty() || newest < next_judge_) return false;
    if (avg_hi_ > newest) {  // the speed average had taken it in
      vn_sum_ -= ring_->at(newest)[vn_col_];
      ve_sum_ -= ring_->at(newest)[ve_col_];
      avg_hi_ = newest;
    }
    if (spike_end_ > newest) {  // so had the spike test's windows
      for (auto& window : spike_windows_) window.pop_back();
      spike_end_ = newest;
    }
    ring_->pop_back();
    drop("spike");
    last_accepted_t_ = before_last_accepted_t_;
    before_last_accepted_t_ = -std::numeric_limits<double>::infinity();  // one at a time
    return true;
  }

  void drop(const char* reason) { ++result_.dropped[reason]; }

  // A clean that keeps nothing, or less than clean.min_kept_share, fails naming the rule that
  // dropped the most rows and the keys that set it: an empty output that exits 0 hides the cause.
  void check_kept_enough() const {
    const auto kept = out_.written, in = result_.rows_in;
    if (kept > 0 && static_cast<double>(kept) >= config_.min_kept_share * static_cast<double>(in)) return;
    std::string worst = result_.reasons().front();
    for (const auto& reason : result_.reasons())
      if (result_.dropped.at(reason) > result_.dropped.at(worst)) worst = reason;
    char share[64];
    std::snprintf(share, sizeof share, "%.1f %%", in > 0 ? 100.0 * static_cast<double>(kept) / static_cast<double>(in) : 0.0);
    throw DataError(reader_.path() + ": clean kept " + std::to_string(kept) + " of " + std::to_string(in) + " rows (" + share +
                    (kept > 0 ? ", less than clean.min_kept_share" : "") + "); " + std::to_string(result_.dropped.at(worst)) +
                    " were dropped as " + worst + ": " + clean_drop_rule_hint(worst));
  }

  double time_of(std::int64_t seq) const { return ring_->at(seq)[t_col_]; }

  // Rows a judged row looks ahead at: its spike neighbours, and for a displacement record's
  // jump test the spike verdicts of the next two rows (its neighbour when the next is a spike).
  std::int64_t look_ahead() const { return config_.spike.half_window + (displacement_ ? 2 : 0); }

  // Judges every row whose look-ahead is complete (or all remaining rows at the end).
  void judge_ready(bool at_end) {
    const std::int64_t ahead = look_ahead();
    const double half_w = displacement_ ? 0.0 : 0.5 * config_.stationary.window_s;
    while (next_judge_ < ring_->end_seq()) {
      const std::int64_t newest = ring_->end_seq() - 1;
      if (!at_end && (newest - next_judge_ < ahead || time_of(newest) < time_of(next_judge_) + half_w)) break;
      judge(next_judge_);
      ++next_judge_;
      release_old();
    }
  }

  // The spike test of row `seq` over the rows within h of it; rows are tested in order.
  void spike_test(std::int64_t seq) {
    double* row = ring_->at(seq);
    const std::int64_t h = config_.spike.half_window;
    const std::int64_t lo = std::max(ring_->front_seq(), seq - h), hi = std::min(ring_->end_seq() - 1, seq + h);
    // The channels' sorted windows slide to [lo, hi]: the rows leaving, then those entering
    // (one row in for one out, as a row is tested, in one pass).
    for (; spike_begin_ < lo && spike_end_ <= hi && spike_end_ > spike_begin_; ++spike_begin_, ++spike_end_) {
      const double* entering = ring_->at(spike_end_);
      for (std::size_t k = 0; k < cols_.spike.size(); ++k) spike_windows_[k].slide(entering[cols_.spike[k]]);
    }
    for (; spike_begin_ < lo; ++spike_begin_)
      for (auto& window : spike_windows_) window.pop_front();
    for (; spike_end_ <= hi; ++spike_end_) {
      const double* entering = ring_->at(spike_end_);
      for (std::size_t k = 0; k < cols_.spike.size(); ++k) spike_windows_[k].push_back(entering[cols_.spike[k]]);
    }
    if (hi - lo + 1 >= 3) {
      for (std::size_t k = 0; k < cols_.spike.size(); ++k) {
        if (is_spike(row[cols_.spike[k]], spike_windows_[k], config_.spike.threshold, config_.spike.min_scale)) {
          row[in_cols_.size() + kSpike] = 1.0;
          break;
        }
      }
    }
  }

  // A displacement record's jump test of row `seq` (not a spike): the divided second difference
  // of each displacement over the last row kept and the next row that is not a spike, each
  // within gap_s; a row without both neighbours is not tested.
  bool is_jump(std::int64_t seq) const {
    if (!config_.jump.max_accel_mps2 || !last_kept_.have) return false;
    const double* row = ring_->at(seq);
    const double t = row[t_col_];
    const double* next = nullptr;
    for (std::int64_t k = seq + 1; k < std::min(spiked_, ring_->end_seq()) && k <= seq + 2; ++k)
      if (ring_->at(k)[in_cols_.size() + kSpike] == 0.0) {
        next = ring_->at(k);
        break;
      }
    if (next == nullptr) return false;
    const double t0 = last_kept_.t, t2 = next[t_col_];
    if (!(t - t0 <= config_.gap_s) || !(t2 - t <= config_.gap_s)) return false;
    for (int c = 0; c < 3; ++c) {
      const double x0 = last_kept_.v[c], x1 = row[disp_[c]], x2 = next[disp_[c]];
      const double accel = 2.0 * ((x2 - x1) / (t2 - t) - (x1 - x0) / (t - t0)) / (t2 - t0);
      if (std::abs(accel) > *config_.jump.max_accel_mps2) return true;
    }
    return false;
  }

  void judge(std::int64_t seq) {
    double* row = ring_->at(seq);
    const double t = row[t_col_];
    // The spike verdicts of this row and, for a displacement record, of the two after it.
    const std::int64_t tested_to = std::min(ring_->end_seq() - 1, seq + (displacement_ ? 2 : 0));
    for (; spiked_ <= tested_to; ++spiked_) spike_test(spiked_);
    if (displacement_) {
      judge_displacement(seq, t);
      return;
    }
    // Centred moving average of the horizontal velocity VECTOR, maintained incrementally: the
    // orbital velocity of a drifting hull averages out of the vector, not out of its magnitude.
    const double half_w = 0.5 * config_.stationary.window_s;
    while (avg_hi_ < ring_->end_seq() && time_of(avg_hi_) <= t + half_w) {
      vn_sum_ += ring_->at(avg_hi_)[vn_col_];
      ve_sum_ += ring_->at(avg_hi_)[ve_col_];
      ++avg_hi_;
    }
    while (avg_lo_ < seq && time_of(avg_lo_) < t - half_w) {
      vn_sum_ -= ring_->at(avg_lo_)[vn_col_];
      ve_sum_ -= ring_->at(avg_lo_)[ve_col_];
      ++avg_lo_;
    }
    const double in_window = static_cast<double>(avg_hi_ - avg_lo_);
    const double mean_speed = std::hypot(vn_sum_ / in_window, ve_sum_ / in_window);
    const bool slow = mean_speed < config_.stationary.speed_mps;
    const bool gap = seq > 0 && prev_judged_t_ > -std::numeric_limits<double>::infinity() && t - prev_judged_t_ > config_.gap_s;
    prev_judged_t_ = t;
    if (gap) finish_run();
    if (!slow) {
      finish_run();
      emit(seq);
      return;
    }
    if (run_start_ < 0) {
      run_start_ = seq;
      run_start_t_ = t;
      before_run_ = out_;
    }
    if (run_stationary_) {
      discard(seq);
      return;
    }
    emit(seq);  // held back: the run may still turn out stationary
    if (t - run_start_t_ >= config_.stationary.min_duration_s) {
      run_stationary_ = true;
      // The run's rows are dropped: spikes among them were counted when emitted, the others
      // count as stationary; the output continues as if they had never been emitted.
      result_.dropped["stationary"] += out_.written - before_run_.written;
      out_ = before_run_;
      pending_.clear();
    }
  }

  // A displacement record's row: a spike, a jump (the next row kept starts a new piece), or kept.
  // There is no stationary test (a buoy does not make way).
  void judge_displacement(std::int64_t seq, double t) {
    const double* row = ring_->at(seq);
    if (prev_judged_t_ > -std::numeric_limits<double>::infinity() && t - prev_judged_t_ > config_.gap_s) last_kept_.have = false;
    prev_judged_t_ = t;
    if (row[in_cols_.size() + kSpike] != 0.0) {
      drop("spike");
      return;
    }
    if (is_jump(seq)) {
      drop("jump");
      out_.new_piece = true;
      return;
    }
    emit(seq);
    last_kept_.have = true;
    last_kept_.t = t;
    for (int c = 0; c < 3; ++c) last_kept_.v[c] = row[disp_[c]];
  }

  // Ends the current slow run: rows of a short run are kept, a stationary run was already dropped.
  void finish_run() {
    if (run_start_ >= 0 && !run_stationary_) pending_.flush_to(*writer_);
    run_start_ = -1;
    run_stationary_ = false;
  }

  bool holding() const { return run_start_ >= 0 && !run_stationary_; }

  void discard(std::int64_t seq) { drop(ring_->at(seq)[in_cols_.size() + kSpike] != 0.0 ? "spike" : "stationary"); }

  void emit(std::int64_t seq) {
    const double* row = ring_->at(seq);
    if (row[in_cols_.size() + kSpike] != 0.0) {
      drop("spike");
      return;
    }
    const double t = row[t_col_];
    if (out_.written == 0 || t - out_.last_written_t > config_.gap_s || out_.new_piece) {
      if (out_.written > 0) out_.duration_s += out_.piece_end_t - out_.piece_start_t;
      ++out_.pieces;
      out_.piece_start_t = t;
      out_.new_piece = false;
    }
    if (out_.written == 0) kept_from_ = t;
    out_.piece_end_t = t;
    // The quaternion continuous with the previous written row's.
    const bool flip = cols_.has_quat && keep_quaternion_continuous(row, cols_.quat, out_.prev_quat, out_.written > 0);
    const bool as_text = verbatim_ && !flip;
    std::size_t k = 0;
    if (!as_text) {
      if (!used_.empty()) io::fill_unused_numbers(ring_->text(seq), used_, ring_->at(seq));
      for (int c : passthrough_) {
        const bool q = flip && (c == cols_.quat[0] || c == cols_.quat[1] || c == cols_.quat[2] || c == cols_.quat[3]);
        out_row_[k++] = q ? -row[c] : row[c];
      }
    }
    const std::size_t derived = k;
    if (!displacement_) {
      const double angles[3] = {row[yaw_col_], row[roll_col_], row[pitch_col_]};
      for (double a : angles) {
        out_row_[k++] = std::sin(a);
        out_row_[k++] = std::cos(a);
      }
    }
    out_row_[k++] = out_.pieces - 1;
    if (holding() && as_text) {
      pending_.add(ring_->text(seq), out_row_.data() + derived, k - derived);
    } else if (holding()) {
      pending_.add({}, out_row_.data(), k);
    } else if (as_text) {
      writer_->row_after_text(ring_->text(seq), out_row_.data() + derived, k - derived);
    } else {
      writer_->row(out_row_.data(), k);
    }
    out_.last_written_t = t;
    ++out_.written;
  }

  // Pops rows that no window (spike neighbours, speed average, current run) needs any more.
  void release_old() {
    // (A slow run's rows are not kept: they were emitted into pending_ when judged.)
    const std::int64_t keep_from =
        displacement_ ? next_judge_ - config_.spike.half_window : std::min(next_judge_ - config_.spike.half_window, avg_lo_);
    while (!ring_->empty() && ring_->front_seq() < keep_from) ring_->pop_front();
  }

  io::LogReader& reader_;
  const CleanConfig& config_;
  std::vector<std::string> in_cols_, out_header_;
  std::vector<int> passthrough_;
  CleanColumns cols_;  // where the rules find their channels
  int t_col_, roll_col_, pitch_col_, yaw_col_, vn_col_, ve_col_;
  bool displacement_ = false;  // a wave buoy's displacement record (is_displacement_record)
  int disp_[3] = {-1, -1, -1};  // disp_up, disp_north, disp_east
  std::size_t width_ = 0;
  bool verbatim_ = false;  // rows carry their source text, written unchanged
  std::vector<unsigned char> used_;  // per input column, whether its values are read (empty: all are)
  std::unique_ptr<RowRing> ring_;
  std::unique_ptr<io::CsvWriter> writer_;
  std::vector<double> out_row_;
  // Per spike channel, its values over the rows [spike_begin_, spike_end_) of the ring.
  std::vector<SortedWindow> spike_windows_;
  std::int64_t spike_begin_ = 0, spike_end_ = 0;
  std::int64_t spiked_ = 0;  // the next row to spike-test (rows before it have their verdict)
  CleanResult result_;
  double last_accepted_t_ = -std::numeric_limits<double>::infinity();
  double before_last_accepted_t_ = -std::numeric_limits<double>::infinity();  // the accepted row before it
  double prev_judged_t_ = -std::numeric_limits<double>::infinity();
  std::int64_t next_judge_ = 0, avg_lo_ = 0, avg_hi_ = 0;
  double vn_sum_ = 0.0, ve_sum_ = 0.0;
  std::int64_t run_start_ = -1;
  double run_start_t_ = 0.0;
  bool run_stationary_ = false;
  // What the output has seen so far: restored to its value at a run's start when the run
  // turns out stationary.
  struct Output {
    std::int64_t written = 0;
    int pieces = 0;
    double last_written_t = 0.0, piece_start_t = 0.0, piece_end_t = 0.0;
    double duration_s = 0.0;  // of the pieces finished so far
    double prev_quat[4] = {1.0, 0.0, 0.0, 0.0};
    bool new_piece = false;  // a jump was dropped: the next row written starts a piece
  };
  Output out_, before_run_;
  PendingRows pending_;
  std::optional<DeployedSpan> span_;
  bool last_accepted_in_ring_ = true;  // the last row past the per-row checks entered the ring
  double kept_from_ = 0.0;             // the first written row's time
  // A displacement record's last row kept, the jump test's previous neighbour.
  struct Kept {
    bool have = false;
    double t = 0.0, v[3] = {0.0, 0.0, 0.0};
  };
  Kept last_kept_;
};

}  // namespace

CleanResult clean_log(const std::string& input, const std::string& format_path, const std::string& output,
                      const CleanConfig& config, const io::FormatOverrides& format_overrides, std::string* input_sha256) {
  auto reader = io::open_log(input, format_path, format_overrides, input_sha256 != nullptr);
  std::optional<DeployedSpan> span;
  if (config.deployment.on() && is_displacement_record(reader->columns()))
    span = find_deployed_span_of(input, format_path, format_overrides, config, reader->path());
  Cleaner cleaner(*reader, output, config, span);
  CleanResult result = cleaner.run();
  if (input_sha256) *input_sha256 = reader->sha256_hex();
  return result;
}

}  // namespace wavedir::data
