// sweep: every configuration of a hyperparameter grid trained and scored over seeds (the
// paper's Table II), in parallel, resumable and shardable trials; `sweep merge` combines shards.
#include <filesystem>

#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/experiment/sweep.hpp"
#include "wavedir/experiment/sweep_params.hpp"
#include "wavedir/io/folder_lock.hpp"
#include "wavedir/io/new_folders.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::app {
namespace {

// Two sweeps (or merges) writing one folder would build its window sets twice at once: the
// second is refused while the first holds the folder. Creates the folder when missing.
io::FolderLock lock_output_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw DataError(dir + ": cannot create the output folder (" + ec.message() + ")");
  return io::FolderLock(dir, "sweep");
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string data, out, merge_out;
    std::vector<std::string> inputs, shards;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&experiment::sweep_section(), &data::window_section(), &train::train_section(),
                             &metrics::eval_section()};
  auto* cmd = app.add_subcommand("sweep", "train and score every configuration of a hyperparameter grid (the paper's Table II)");
  add_config_options(cmd, o->common, sections);
  auto* data = cmd->add_option("--data,-d", o->data,
                               "folder written by `wavedir window` (grids over train and eval keys only)")
                   ->check(CLI::ExistingDirectory);
  cmd->add_option("--input,-i", o->inputs,
                  "segmented CSV (repeat for several trajectories): windowed once per distinct window section")
      ->check(CLI::ExistingFile)
      ->excludes(data);
  // Not CLI11-required: `sweep merge` has an --out of its own. The help says so instead.
  cmd->add_option("--out,-o", o->out,
                  "REQUIRED (but with merge): output folder: sweep.json, sweep.csv, sweep.md, trials/ and windows/ (a "
                  "rerun reuses finished trials)");
  add_param_alias(cmd, o->common, "--jobs,-j", "sweep.jobs");
  add_param_alias(cmd, o->common, "--shard", "sweep.shard");

  auto* merge = cmd->add_subcommand("merge", "combine the outputs of a sweep's shards into the table of an unsharded run");
  merge->add_option("--out,-o", o->merge_out, "output folder: sweep.json, sweep.csv, sweep.md and trials/")->required();
  merge->add_option("shards", o->shards, "the shards' output folders (SHARD_OUT...)")->required()->check(CLI::ExistingDirectory);
  merge->callback([o] {
    io::OutputPlan plan;
    for (const auto& shard : o->shards) plan.input("shard", shard);
    // The shards usually sit inside --out (scripts/slurm/submit-sweep.sh): an existing --out
    // declares only the three files merge writes there, so the shards are inputs beside them.
    if (std::filesystem::is_directory(o->merge_out)) {
      for (const char* name : {"sweep.json", "sweep.csv", "sweep.md"})
        plan.output_file("--out", (std::filesystem::path(o->merge_out) / name).string());
    } else {
      plan.output_folder("--out", o->merge_out);
    }
    // A failed merge leaves no folder it made; the trial files it copied go with them.
    io::NewFolders made({{o->merge_out}, {(std::filesystem::path(o->merge_out) / "trials").string(), true}});
    io::OutputTransaction outputs(plan);  // sweep.json, .csv, .md
    const auto lock = lock_output_folder(o->merge_out);
    const auto run = experiment::merge_sweeps(o->merge_out, o->shards);
    outputs.commit();
    made.keep();
    print_result(run.to_report());
  });

  cmd->callback([o, sections, merge] {
    if (merge->parsed()) return;
    if (o->out.empty()) throw ConfigError("sweep: --out is required");
    if (o->data.empty() && o->inputs.empty()) throw ConfigError("sweep: give --data WINDOW_DIR or --input SEG.csv ...");
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    if (!o->data.empty()) {
      plan.input("--data", o->data + "/train.safetensors");
      plan.input("--data", o->data + "/test.safetensors");
    }
    for (const auto& input : o->inputs) plan.input("--input", input);
    plan.output_folder("--out", o->out);
    // A failed sweep keeps its finished trials and window sets (a rerun reuses them), and no
    // folder it made that holds none.
    const std::filesystem::path out(o->out);
    io::NewFolders made({{o->out}, {(out / "trials").string()}, {(out / "windows").string()}});
    io::OutputTransaction outputs(plan);  // sweep.json, .csv, .md (trials/ and windows/ are kept as they finish)
    const auto lock = lock_output_folder(o->out);
    ProgressBar bar("sweep", "epochs");
    experiment::SweepCallbacks callbacks;
    callbacks.on_epoch = [&](std::int64_t done, std::int64_t total) { bar.update(done, total); };
    experiment::SweepData d{o->data, o->inputs};
    const auto run = experiment::run_sweep(config, d, o->out, callbacks);
    bar.finish();
    outputs.commit();
    made.keep();
    print_result(run.to_report());
  });
}

}  // namespace wavedir::app
