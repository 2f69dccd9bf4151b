// The logs windows are cut from: each input loaded, the logs' rate measured, and resampled
// when the window rate is below it (window_logs.hpp).
#include "window_logs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <sys/mman.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/data/position.hpp"
#include "wavedir/data/stream_rate.hpp"
#include "wavedir/io/csv.hpp"

namespace wavedir::data {
namespace {

// Reserves `rows` in `column` and has the kernel back the new capacity with pages at once:
// filled row by row, every fresh 4 KiB page costs a page fault of its own (about 3 us on the
// virtual machines measured), and the columns of every log are held until the logs' rate is
// known. Only advice: where the kernel does not take it, the pages come as they are touched.
void reserve_backed(std::vector<double>& column, std::size_t rows) {
  column.reserve(rows);
#ifdef MADV_POPULATE_WRITE
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = (reinterpret_cast<std::uintptr_t>(column.data() + column.size()) + kPage - 1) & ~(kPage - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(column.data() + column.capacity()) & ~(kPage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#endif
}

// north_m, east_m of every row relative to the log's first fix (offset_from_fix).
void positions_from_fix(LogColumns& log) {
  const std::size_t rows = log.lat.size();
  reserve_backed(log.north_m, rows), reserve_backed(log.east_m, rows);
  log.north_m.assign(rows, std::nan(""));
  log.east_m.assign(rows, std::nan(""));
  std::size_t first = 0;
  while (first < rows && !(std::isfinite(log.lat[first]) && std::isfinite(log.lon[first]))) ++first;
  if (first == rows) return;
  for (std::size_t i = 0; i < rows; ++i) {
    const auto p = offset_from_fix(log.lat[first], log.lon[first], log.lat[i], log.lon[i]);
    log.north_m[i] = p.north_m;
    log.east_m[i] = p.east_m;
  }
}

// Without a fix: the trapezoid integral of north_vel and east_vel from the first row. Across
// rows that segment removed (turns) it assumes a straight line, so the track is approximate.
void positions_from_velocity(LogColumns& log, const std::vector<double>& vn, const std::vector<double>& ve) {
  const std::size_t rows = vn.size();
  reserve_backed(log.north_m, rows), reserve_backed(log.east_m, rows);
  log.north_m.assign(rows, 0.0);
  log.east_m.assign(rows, 0.0);
  for (std::size_t i = 1; i < rows; ++i) {
    const double dt = log.time[i] - log.time[i - 1];
    const double dn = 0.5 * (vn[i] + vn[i - 1]) * dt, de = 0.5 * (ve[i] + ve[i - 1]) * dt;
    log.north_m[i] = log.north_m[i - 1] + (std::isfinite(dn) ? dn : 0.0);
    log.east_m[i] = log.east_m[i - 1] + (std::isfinite(de) ? de : 0.0);
  }
}

// How many rows a log holds, from its size and the length of its first rows: its columns are
// reserved once instead of growing row by row (each growth a copy onto fresh pages).
class RowEstimate {
 public:
  explicit RowEstimate(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);  // a FIFO: no estimate
    bytes_ = ec ? 0 : static_cast<std::uint64_t>(size);
  }
  // Counts one more row of the log; true once, when the rows seen so far make the estimate.
  bool add(std::string_view line) {
    if (seen_ >= kSample) return false;
    sampled_ += line.size() + 1;
    return ++seen_ == kSample && bytes_ > 0;
  }
  // A few per cent above the mean, as later rows may be shorter.
  std::size_t rows() const { return static_cast<std::size_t>(1.05 * static_cast<double>(bytes_) * kSample / sampled_) + kSample; }

 private:
  static constexpr std::uint64_t kSample = 256;
  std::uint64_t bytes_ = 0, sampled_ = 0, seen_ = 0;
};

void reserve_rows(LogColumns& log, std::vector<double>& north_vel, std::vector<double>& east_vel, std::size_t rows) {
  // The columns this log fills have rows by now; the others stay empty.
  for (auto* column : {&log.time, &log.yaw, &log.transect, &log.piece, &log.wave_dir_rad, &log.lat, &log.lon,
                       &north_vel, &east_vel})
    if (!column->empty()) reserve_backed(*column, rows);
  for (auto& feature : log.features) reserve_backed(feature, rows);
}

// `log` at the resampler's rate: every gap-free run (one transect and piece, no step above
// `max_step_s`, the rule of enumerate_windows) through its own Resampler run, its rows as
// load_window_logs says; `next_piece` counts the runs over all logs.
LogColumns resample_log(const LogColumns& log, const ResampleSpec& spec, const std::vector<bool>& angle,
                        double max_step_s, double& next_piece) {
  const std::size_t F = log.features.size();
  LogColumns out;
  out.path = log.path;
  out.features.assign(F, {});
  Resampler resampler(spec, angle);
  std::vector<double> row(F + 1);
  const std::int64_t rows = log.rows();
  double piece = next_piece;
  for (std::int64_t i = 0; i < rows; ++i) {
    const auto r = static_cast<std::size_t>(i);
    if (i > 0 && (log.transect[r] != log.transect[r - 1] || log.piece[r] != log.piece[r - 1] ||
                  log.time[r] - log.time[r - 1] > max_step_s)) {
      resampler.reset();
      piece += 1.0;
    }
    for (std::size_t f = 0; f < F; ++f) row[f] = log.features[f][r];
    row[F] = log.yaw[r];
    const std::size_t count = resampler.push(log.time[r], row.data());
    for (std::size_t j = 0; j < count; ++j) {
      const double* y = resampler.output(j);
      out.time.push_back(resampler.output_time(j));
      for (std::size_t f = 0; f < F; ++f) out.features[f].push_back(y[f]);
      out.yaw.push_back(y[F]);
      out.transect.push_back(log.transect[r]);
      out.piece.push_back(piece);
      out.wave_dir_rad.push_back(log.wave_dir_rad[r]);
      if (!log.lat.empty()) {
        out.lat.push_back(log.lat[r]);
        out.lon.push_back(log.lon[r]);
      }
      if (!log.north_m.empty()) {
        out.north_m.push_back(log.north_m[r]);
        out.east_m.push_back(log.east_m[r]);
      }
    }
  }
  next_piece = piece + 1.0;
  return out;
}

// Appends the log's time steps within a transect (those its rate is measured from).
void append_steps(const LogColumns& log, std::vector<double>& steps) {
  for (std::size_t i = 1; i < log.time.size(); ++i) {
    const double dt = log.time[i] - log.time[i - 1];
    if (dt > 0 && log.transect[i] == log.transect[i - 1]) steps.push_back(dt);
  }
}

// The median of `values` (reordered), 0 for none.
double median(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// The logs' rate from their median step, rounded to 1 mHz (timestamp jitter moves the median
// step by parts per million, and a 40 Hz log should say 40); 0 without a step.
double rate_of_step(double step) { return step > 0.0 ? std::round(1000.0 / step) / 1000.0 : 0.0; }

// Whether windows at `rate` are taken from logs of rate `measured` by resampling them.
bool downsamples(double rate, double measured) {
  return rate > 0.0 && measured > 0.0 && rate < measured * (1.0 - kRateTolerance);
}

// The rates for logs of median step `step`.
WindowRates window_rates(const WindowConfig& config, double step, const std::string& first_input) {
  WindowRates r;
  r.step = step;
  r.measured = rate_of_step(step);
  r.rate = r.input_rate = config.rate_hz;
  char buf[256];
  if (config.fixed_resample) {
    r.resample = config.fixed_resample;
    r.rate = r.resample->rate_hz;
    r.input_rate = r.resample->input_rate_hz;
  } else if (r.rate <= 0.0) {
    if (r.measured <= 0.0) throw DataError(first_input + ": cannot estimate the rate: fewer than two rows in a transect");
    r.rate = r.input_rate = r.measured;
  } else if (r.measured > 0.0 && r.rate > r.measured * (1.0 + kRateTolerance)) {
    std::snprintf(buf, sizeof buf, "/window/rate_hz: %g Hz is above the logs' rate %g Hz (median time step %.6g s): "
                  "windows cannot be taken faster than the logs' rows", r.rate, r.measured, step);
    throw DataError(first_input + ": " + buf);
  } else if (downsamples(r.rate, r.measured)) {
    r.input_rate = r.measured;
    r.resample = ResampleSpec::design(r.measured, r.rate);
  }
  // Within the tolerance (or the rate unmeasurable): the rows as they are, gaps judged at the
  // stated rate, as before windows could be resampled.
  return r;
}

}  // namespace

LogColumns load_segmented_log(const std::string& path, const std::vector<std::string>& features,
                              const nlohmann::json& wave_dir_deg, std::size_t input_index, std::string* sha256) {
  io::CsvOptions options;
  options.sha256 = sha256 != nullptr;
  io::CsvReader reader(path, options);
  LogColumns log;
  log.path = path;
  log.features.assign(features.size(), {});
  const int c_time = reader.require_column("time"), c_yaw = reader.require_column("yaw");
  const int c_transect = reader.require_column("transect");
  const int c_piece = reader.column_index("piece");
  int c_wave = -1;
  double fixed_wave = 0.0;
  if (wave_dir_deg.is_string()) {
    c_wave = reader.column_index("wave_dir_deg");
    if (c_wave < 0)
      throw DataError(path + ":1: missing column 'wave_dir_deg' (window.wave_dir_deg is \"column\"; set it to the "
                             "direction the waves come from, e.g. --set window.wave_dir_deg=290)");
  } else if (wave_dir_deg.is_array()) {
    fixed_wave = wave_dir_deg.at(input_index).get<double>();
  } else {
    fixed_wave = wave_dir_deg.get<double>();
  }
  // The features of a cleaned log: its columns, `speed` from the horizontal velocity.
  const RowFeatures derive(features, RowFeatures::Input::Cleaned,
                           [&reader](const std::string& name) { return reader.require_column(name); });
  std::vector<double> values(features.size());
  const int c_lat = reader.column_index("lat"), c_lon = reader.column_index("lon");
  const bool has_fix = c_lat >= 0 && c_lon >= 0;
  const int c_north_vel = reader.column_index("north_vel"), c_east_vel = reader.column_index("east_vel");
  const bool has_velocity = c_north_vel >= 0 && c_east_vel >= 0;
  // The cells a row is read from, each once, in the order their errors are reported; `row`
  // holds them by column number (as derive.compute reads them).
  std::vector<int> columns;
  const auto read = [&columns](int c) {
    if (c >= 0 && std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
  };
  if (has_fix) {
    read(c_lat), read(c_lon);
  } else if (has_velocity) {
    read(c_north_vel), read(c_east_vel);
  }
  for (const int c : {c_time, c_yaw, c_transect, c_piece, c_wave}) read(c);
  for (const int c : derive.columns_read()) read(c);
  std::vector<double> row(static_cast<std::size_t>(*std::max_element(columns.begin(), columns.end())) + 1);
  std::vector<double> north_vel, east_vel;
  RowEstimate estimate(path);
  while (reader.next()) {
    if ((log.time.size() & 0x3fff) == 0) throw_if_interrupted();
    if (estimate.add(reader.line_text())) reserve_rows(log, north_vel, east_vel, estimate.rows());
    reader.numbers_of(columns, row.data());
    if (has_fix) {
      log.lat.push_back(row[c_lat]);
      log.lon.push_back(row[c_lon]);
    } else if (has_velocity) {
      north_vel.push_back(row[c_north_vel]);
      east_vel.push_back(row[c_east_vel]);
    }
    log.time.push_back(row[c_time]);
    log.yaw.push_back(row[c_yaw]);
    log.transect.push_back(row[c_transect]);
    log.piece.push_back(c_piece >= 0 ? row[c_piece] : 0.0);
    log.wave_dir_rad.push_back(deg_to_rad(c_wave >= 0 ? row[c_wave] : fixed_wave));
    derive.compute(row.data(), nullptr, values.data());
    for (std::size_t f = 0; f < features.size(); ++f) {
      // A NaN would spread through every statistic and window it touches: refuse it here.
      if (!std::isfinite(values[f])) {
        throw DataError(located(path, reader.line(), derive.nonfinite_input(row.data(), f) + 1,
                                "feature '" + features[f] + "' is not a finite number (" + derive.inputs_text(f) +
                                    "; run clean first, which drops such rows)"));
      }
      log.features[f].push_back(values[f]);
    }
  }
  for (std::size_t i = 0; i < log.time.size(); ++i) {
    if (!std::isfinite(log.time[i]) || !std::isfinite(log.yaw[i]) || !std::isfinite(log.wave_dir_rad[i]))
      throw DataError(path + ": data row " + std::to_string(i + 1) + ": non-finite time, yaw or wave direction (run clean first)");
  }
  if (has_fix) {
    positions_from_fix(log);
  } else if (has_velocity) {
    positions_from_velocity(log, north_vel, east_vel);
  }
  if (sha256) *sha256 = reader.sha256_hex();
  return log;
}

WindowLogs load_window_logs(const std::vector<std::string>& inputs, const std::vector<std::string>& features,
                            const WindowConfig& config, std::vector<std::string>* input_sha256) {
  WindowLogs out;
  if (input_sha256) input_sha256->assign(inputs.size(), "");
  std::vector<double> steps;  // of every log, in order
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    throw_if_interrupted();
    out.logs.push_back(load_segmented_log(inputs[k], features, config.wave_dir_deg, k,
                                          input_sha256 ? &(*input_sha256)[k] : nullptr));
    append_steps(out.logs.back(), steps);
  }
  // Every log is held at its own rate until all are read: the filter is designed at the rate
  // of all of them (their steps' median), which every log of a simulator with clock drift
  // misses on its own by some mHz.
  out.rates = window_rates(config, median(steps), inputs[0]);
  if (out.rates.resample) {
    const auto angle = resample_angle_channels(features);
    double piece = 0.0;
    for (auto& log : out.logs)
      log = resample_log(log, *out.rates.resample, angle, config.gap_factor / out.rates.input_rate, piece);
  }
  return out;
}

}  // namespace wavedir::data
