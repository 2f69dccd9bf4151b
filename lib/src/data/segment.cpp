#include "wavedir/data/segment.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "wavedir/core/json_text.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/data/pending_rows.hpp"
#include "wavedir/io/csv.hpp"

namespace wavedir::data {

using params::Json;
using params::Type;

const params::SectionBinder<SegmentConfig>& segment_binder() {
  static const auto& binder = params::declare_section<SegmentConfig>(
      "segment", "finds transects: straight runs at a steady heading and speed",
      [](params::SectionBinder<SegmentConfig>& b) {
        b.add("speed_mps", "a transect moves faster than this, m/s (trailing average)", &SegmentConfig::speed_mps)
            .at_least(0.0);
        b.add("speed_window_s", "trailing averaging window of the speed, s", &SegmentConfig::speed_window_s)
            .range(0.0, 600.0);
        b.add("heading_tolerance_deg", "the yaw stays within this of the circular mean of the run so far, deg",
              &SegmentConfig::heading_tolerance_deg)
            .range(0.0, 180.0);
        b.add("min_duration_s", "shorter runs are not transects, s", &SegmentConfig::min_duration_s).at_least(0.0);
        b.add("gap_s", "a larger time step ends a transect, s", &SegmentConfig::gap_s).at_least(0.0);
      });
  return binder;
}

const params::Section& segment_section() { return segment_binder().section(); }

nlohmann::json SegmentResult::to_json() const {
  Json j;
  j["rows_in"] = rows_in;
  j["rows_out"] = rows_out;
  j["mode"] = mode;
  j["transects"] = Json::array();
  for (const auto& t : transects) {
    j["transects"].push_back({{"id", t.id},
                              {"start_s", t.start},
                              {"end_s", t.end},
                              {"duration_s", t.end - t.start},
                              {"rows", t.rows},
                              {"mean_heading_deg", t.mean_heading_deg}});
  }
  return j;
}

std::vector<std::pair<double, double>> load_manual_transects(const std::string& path) {
  if (!std::ifstream(path)) throw ConfigError(path + ": cannot open the transects file");
  Json j = parse_json_file(path, "transects file");
  std::string base;
  if (j.is_object()) {
    if (!j.contains("transects")) throw ConfigError(path + ": /transects: missing (expected [[start, end], ...])");
    j = j["transects"];
    base = "/transects";
  }
  if (!j.is_array()) throw ConfigError(path + ": " + (base.empty() ? "/" : base) + ": expected [[start, end], ...]");
  std::vector<std::pair<double, double>> ranges;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string ptr = base + "/" + std::to_string(i);
    const auto& e = j[i];
    if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
      throw ConfigError(path + ": " + ptr + ": expected [start, end] in seconds");
    const double a = e[0].get<double>(), b = e[1].get<double>();
    if (!(a < b)) throw ConfigError(path + ": " + ptr + ": start must be before end");
    if (!ranges.empty() && a <= ranges.back().second)
      throw ConfigError(path + ": " + ptr + ": overlaps or precedes the previous transect (sort them by time)");
    ranges.emplace_back(a, b);
  }
  return ranges;
}

void TransectFinder::add(double time, double yaw, double speed, double piece) {
  ++index_;
  // Trailing mean speed over speed_window_s (orbital velocity makes the instantaneous one oscillate).
  speed_window_.emplace_back(time, speed);
  speed_sum_ += speed;
  while (speed_window_[speed_front_].first < time - config_.speed_window_s) speed_sum_ -= speed_window_[speed_front_++].second;
  if (speed_front_ > 4096) {  // compact the queue so memory stays bounded
    speed_window_.erase(speed_window_.begin(), speed_window_.begin() + static_cast<std::ptrdiff_t>(speed_front_));
    speed_front_ = 0;
  }
  const double mean_speed = speed_sum_ / static_cast<double>(speed_window_.size() - speed_front_);
  const bool fast = mean_speed > config_.speed_mps;
  if (run_first_ >= 0) {
    const double run_mean = std::atan2(sin_sum_, cos_sum_);
    const bool same_run = fast && piece == last_piece_ && time > last_t_ && time - last_t_ <= config_.gap_s &&
                          std::abs(wrap_pi(yaw - run_mean)) <= deg_to_rad(config_.heading_tolerance_deg);
    if (!same_run) close_run();
  }
  if (fast) {
    if (run_first_ < 0) {
      run_first_ = index_;
      run_start_t_ = time;
      cos_sum_ = sin_sum_ = 0;
    }
    cos_sum_ += std::cos(yaw);
    sin_sum_ += std::sin(yaw);
  }
  last_t_ = time;
  last_piece_ = piece;
}

void TransectFinder::close_run() {
  if (run_first_ >= 0 && last_t_ - run_start_t_ >= config_.min_duration_s) found_.push_back({run_first_, index_ - 1});
  run_first_ = -1;
}

std::vector<RowRange> TransectFinder::finish() {
  ++index_;  // close_run ends the run at the last row added
  close_run();
  return found_;
}

namespace {

struct Columns {
  int time, yaw, vn, ve, piece, transect;
};

Columns find_columns(const io::CsvReader& r) {
  Columns c;
  c.time = r.require_column("time");
  c.yaw = r.require_column("yaw");
  c.vn = r.require_column("north_vel");
  c.ve = r.require_column("east_vel");
  c.piece = r.column_index("piece");
  c.transect = r.column_index("transect");
  return c;
}

}  // namespace

SegmentResult segment_log(const std::string& input, const std::string& manual_path, const std::string& output,
                          const SegmentConfig& config, std::string* input_sha256) {
  SegmentResult result;
  const bool manual = !manual_path.empty();
  std::vector<std::pair<double, double>> time_ranges;  // manual: the ranges to keep, by time
  if (manual) {
    result.mode = "manual";
    time_ranges = load_manual_transects(manual_path);
  } else {
    result.mode = "automatic";
  }

  io::CsvOptions options;
  options.sha256 = input_sha256 != nullptr;
  io::CsvReader reader(input, options);
  const Columns c = find_columns(reader);
  std::vector<std::string> header;
  std::vector<int> passthrough;
  for (std::size_t i = 0; i < reader.header().size(); ++i) {
    if (static_cast<int>(i) == c.transect) continue;  // re-segmenting replaces the old ids
    header.push_back(reader.header()[i]);
    passthrough.push_back(static_cast<int>(i));
  }
  header.push_back("transect");
  io::CsvWriter writer(output, header);
  std::vector<double> values(reader.header().size()), out_row(header.size());
  // Rows that go out verbatim need only the values the rule reads; the other cells are checked
  // but not converted (every value is when the old ids are replaced, as they are re-formatted).
  std::vector<unsigned char> used(values.size(), c.transect >= 0 ? 1 : 0);
  for (int col : {c.time, c.yaw, c.vn, c.ve, c.piece})
    if (col >= 0) used[static_cast<std::size_t>(col)] = 1;
  // A row goes out with its transect id: its fields verbatim when the input has no transect
  // column (only the id is formatted), else every value re-formatted without the old id.
  // Automatic transects are known only once their run lasts long enough: until then the run's
  // rows are held back in `pending`, and forgotten when the run ends short.
  PendingRows pending(output);
  const auto write_row = [&](int id, bool hold) {
    const double transect = id;
    if (c.transect < 0) {
      if (hold)
        pending.add(reader.line_text(), &transect, 1);
      else
        writer.row_after_text(reader.line_text(), &transect, 1);
      return;
    }
    std::size_t k = 0;
    for (int col : passthrough) out_row[k++] = values[static_cast<std::size_t>(col)];
    out_row[k] = transect;
    if (hold)
      pending.add({}, out_row.data(), out_row.size());
    else
      writer.row(out_row.data(), out_row.size());
  };

  std::vector<CircularMean> headings;  // manual: per range id
  TransectFinder finder(config);
  Transect run;          // automatic: the current run, a transect if it lasts
  CircularMean run_heading;
  bool run_known = false;  // the current run is a transect (its rows are written, not held)
  const auto end_run = [&]() {
    if (run_known) {
      run.mean_heading_deg = wrap360(rad_to_deg(run_heading.mean()));
      result.transects.push_back(run);
    } else {
      pending.clear();
    }
    run_known = false;
  };
  std::size_t range = 0;
  std::int64_t index = -1;
  while (reader.next()) {
    ++index;
    if ((index & 0x3fff) == 0) throw_if_interrupted();
    // Every cell of a row that may go out is checked, so that a non-numeric cell is an error
    // (file, line, column) even where the value is passed through verbatim. (Manual ranges
    // read only the time of the rows outside them, and replace the old ids unread.)
    const auto parse_row = [&]() {
      if (c.transect < 0) return reader.numbers(values.data(), values.size(), used);
      if (!manual) return reader.numbers(values.data(), values.size());
      for (std::size_t i = 0; i < values.size(); ++i)
        if (static_cast<int>(i) != c.transect) values[i] = reader.number(static_cast<int>(i));
    };
    if (manual) {
      const double t = reader.number(c.time);
      while (range < time_ranges.size() && t > time_ranges[range].second) ++range;
      if (!(range < time_ranges.size() && t >= time_ranges[range].first)) continue;
      parse_row();
      const double yaw = values[static_cast<std::size_t>(c.yaw)];
      // Manual ranges may be empty; ids stay the range's index so they match the user's file.
      const int id = static_cast<int>(range);
      if (headings.size() <= range) headings.resize(range + 1);
      if (result.transects.empty() || result.transects.back().id != id) {
        Transect tr;
        tr.id = id;
        tr.start = t;
        result.transects.push_back(tr);
      }
      auto& tr = result.transects.back();
      tr.end = t;
      ++tr.rows;
      headings[range].add(yaw);
      write_row(id, false);
      ++result.rows_out;
      continue;
    }
    parse_row();
    const double t = values[static_cast<std::size_t>(c.time)], yaw = values[static_cast<std::size_t>(c.yaw)];
    const std::int64_t first_before = finder.run_first();
    finder.add(t, yaw, std::hypot(values[static_cast<std::size_t>(c.vn)], values[static_cast<std::size_t>(c.ve)]),
               c.piece >= 0 ? values[static_cast<std::size_t>(c.piece)] : 0.0);
    if (first_before >= 0 && finder.run_first() != first_before) end_run();
    if (finder.run_first() < 0) continue;  // a row outside every run
    if (finder.run_first() == index) {     // a run begins
      run = Transect{};
      run.id = static_cast<int>(finder.found());
      run.start = t;
      run_heading = CircularMean{};
    }
    run.end = t;
    ++run.rows;
    run_heading.add(yaw);
    write_row(run.id, !run_known);
    if (!run_known && finder.run_is_transect()) {  // long enough now: its held rows go out
      pending.flush_to(writer);
      run_known = true;
    }
  }
  if (!manual) {
    const bool in_run = finder.run_first() >= 0;
    finder.finish();
    if (in_run) end_run();
    for (const auto& tr : result.transects) result.rows_out += tr.rows;
  } else {
    for (auto& tr : result.transects) tr.mean_heading_deg = wrap360(rad_to_deg(headings[static_cast<std::size_t>(tr.id)].mean()));
  }
  result.rows_in = index + 1;
  if (input_sha256) *input_sha256 = reader.sha256_hex();
  throw_if_interrupted();  // the last chance before the output exists
  writer.commit();
  return result;
}

}  // namespace wavedir::data
