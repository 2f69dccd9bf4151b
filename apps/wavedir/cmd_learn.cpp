// train and eval: the learning core's commands (issue 4, DESIGN.md §5).
#include <chrono>
#include <filesystem>

#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/predictions.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::app {

void add_train_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string data, out, report, epochs_log;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("train", "train a model on window files (DIR/train.safetensors)");
  add_config_options(cmd, o->common);
  cmd->add_option("--data,-d", o->data, "folder written by `wavedir window`, or a train.safetensors file")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out,-o", o->out, "checkpoint to write (.safetensors)")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->add_option("--epochs-log", o->epochs_log, "write one JSON line per epoch here");
  cmd->callback([o] {
    const auto config = resolve_config({&train::train_section(), &data::clean_section(), &data::segment_section()}, o->common);
    train::train_config_from_json(config["train"]);  // every config error before any work
    const std::string path = std::filesystem::is_directory(o->data) ? o->data + "/train.safetensors" : o->data;
    const auto set = data::load_windows(path);
    const auto start = std::chrono::steady_clock::now();
    ProgressBar bar("train", "batches");
    std::string epoch_lines;
    train::TrainCallbacks callbacks;
    const int epochs = config["train"]["epochs"].get<int>();
    callbacks.on_batch = [&](int epoch, std::int64_t done, std::int64_t per_epoch) {
      bar.update((epoch - 1) * per_epoch + done, epochs * per_epoch);
    };
    callbacks.on_epoch = [&](const train::EpochStats& e) {
      epoch_lines += nlohmann::json{{"epoch", e.epoch}, {"train_loss", e.train_loss},
                                    {"val_loss", e.val_loss ? nlohmann::json(*e.val_loss) : nlohmann::json()},
                                    {"windows_per_s", e.windows_per_s}}
                         .dump() +
                     "\n";
    };
    auto run = experiment::run_train(config, set, callbacks, o->out);
    bar.finish();
    experiment::save_train_run(run, o->out);
    if (!o->epochs_log.empty()) io::write_file_atomic(o->epochs_log, epoch_lines);
    io::Report report("train");
    report.set_config(config);
    report.add_input(path, set.count);
    report.set_seed(config["train"]["seed"].get<std::uint64_t>());
    report.set_threads(config["train"]["threads"].get<int>());
    report.results() = run.results;
    report.results()["checkpoint"] = o->out;
    report.timings()["total_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.timings()["train_s"] = run.result.seconds;
    if (!o->report.empty()) report.write(o->report);
    print_result(report.to_json());
  });
}

void add_eval_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string model, out, predictions, format;
    std::vector<std::string> data;
    std::optional<double> reference, smooth;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("eval", "evaluate a model on a window file or on raw/cleaned logs");
  add_config_options(cmd, o->common);
  cmd->add_option("--model,-m", o->model, "checkpoint written by `wavedir train`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--data,-d", o->data, "TEST.safetensors, or one or more logs (CSV, or exports with --format)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for logs from another export")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "report JSON to write")->required();
  cmd->add_option("--predictions", o->predictions, "per-window predictions CSV");
  cmd->add_option("--reference-dir", o->reference, "true wave direction (from), deg: the mean estimate's signed error")
      ->check(CLI::Range(0.0, 360.0));
  cmd->add_option("--smooth", o->smooth, "trailing circular moving average, s (0: off)")->check(CLI::Range(0.0, 3600.0));
  cmd->callback([o] {
    CommonOptions common = o->common;
    if (o->reference) common.sets.push_back("eval.reference_dir_deg=" + nlohmann::json(*o->reference).dump());
    if (o->smooth) common.sets.push_back("eval.smooth_s=" + nlohmann::json(*o->smooth).dump());
    const auto config = resolve_config({&metrics::eval_section()}, common);
    const auto eval_config = metrics::eval_config_from_json(config["eval"]);
    const auto start = std::chrono::steady_clock::now();
    const auto run = experiment::run_eval(o->model, o->data, o->format, eval_config);
    if (!o->predictions.empty()) metrics::write_predictions_csv(o->predictions, run.samples, run.evaluation);
    io::Report report("eval");
    report.set_config(config);
    report.add_input(o->model, std::nullopt);
    for (const auto& [path, rows] : run.inputs) report.add_input(path, rows);
    report.metrics() = run.results["metrics"];
    report.results() = {{"baselines", run.results["baselines"]},
                        {"windows", run.results["windows"]},
                        {"features", run.results["features"]},
                        {"model", run.results["model"]}};
    report.timings()["total_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.write(o->out);
    print_result(report.to_json());
  });
}

}  // namespace wavedir::app
