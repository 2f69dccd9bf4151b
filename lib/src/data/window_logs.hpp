#pragma once
// The logs of make_windows (window.cpp) as windows are cut from them: loaded, their rate
// measured, and resampled when the window rate asks it. Private to the data area.
#include <optional>
#include <string>
#include <vector>

#include "wavedir/data/resample.hpp"
#include "wavedir/data/window.hpp"

namespace wavedir::data {

// The rates of a window stage.
struct WindowRates {
  double step = 0.0;        // the logs' median time step within a transect (0: none)
  double measured = 0.0;    // 1 / step rounded to 1 mHz (0: unmeasured)
  double rate = 0.0;        // the windows' rate
  double input_rate = 0.0;  // the rate gaps are judged at before resampling (the filter's)
  std::optional<ResampleSpec> resample;  // set when the logs are resampled
};

struct WindowLogs {
  std::vector<LogColumns> logs;  // one per input, in order, at the windows' rate
  WindowRates rates;
};

// Every input loaded (load_segmented_log) and, when `config` asks for a lower rate than the
// logs' (or gives the checkpoint's resampling), resampled: each output row takes its features
// and yaw from the resampler, its transect, wave direction and position from the input row
// that completed it, and piece = the index of its gap-free run counted over all logs, so that
// no window spans two runs. DataError as make_windows documents (a rate above the logs', no
// rate to measure). `input_sha256` as make_windows'.
WindowLogs load_window_logs(const std::vector<std::string>& inputs, const std::vector<std::string>& features,
                            const WindowConfig& config, std::vector<std::string>* input_sha256);

}  // namespace wavedir::data
