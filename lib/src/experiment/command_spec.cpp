#include "wavedir/experiment/command_spec.hpp"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "wavedir/data/clean.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/experiment/compare_params.hpp"
#include "wavedir/experiment/sweep_params.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/sim/sim_params.hpp"
#include "wavedir/spectral/spectral_params.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;

namespace {

FileRole in(std::string option, FileKind kind = FileKind::File) {
  FileRole role;
  role.option = std::move(option);
  role.kind = kind;
  return role;
}

FileRole out(std::string option, FileKind kind = FileKind::File) {
  FileRole role = in(std::move(option), kind);
  role.output = true;
  return role;
}

// A role with its command-line flag; the option is the flag's first name ("--input" of
// "--input,-i").
FileRole in_flag(FileFlag flag, FileKind kind = FileKind::File) {
  FileRole role = in(flag.names.substr(0, flag.names.find(',')), kind);
  role.flag = std::move(flag);
  return role;
}
FileRole out_flag(FileFlag flag, FileKind kind = FileKind::File) {
  FileRole role = in_flag(std::move(flag), kind);
  role.output = true;
  return role;
}

constexpr bool kRequired = true, kOptional = false;

// The flags several commands share, declared once.
FileRole format_input() {
  return in_flag({"--format", "format file for another export (configs/formats/)", kOptional, false, PathCheck::File});
}
// eval's and predict's --model: repeated, an ensemble of checkpoints of one pipeline.
FileRole models_input() {
  return in_flag({"--model,-m", "checkpoint written by `wavedir train`; repeat for an ensemble of models of one pipeline "
                  "(docs/metrics.md \"Ensembles\")", kRequired, true, PathCheck::File});
}
FileRole report_output() { return out_flag({"--report", "also write the report JSON here"}); }

// A folder inside --out that the command writes: `survival` says whether its files outlive a
// failure.
FileRole out_subfolder(std::string name, Survival survival) {
  FileRole role = out("--out", FileKind::Subfolder);
  role.subfolder = std::move(name);
  role.survival = survival;
  return role;
}

std::vector<CommandSpec> declare() {
  FileRole sweep_out = out("--out", FileKind::Folder);
  sweep_out.locked = true;  // two sweeps on one folder would build its window sets twice at once
  FileRole merge_out = sweep_out;
  merge_out.staged = {"sweep.json", "sweep.csv", "sweep.md"};
  // Not CLI-required: `sweep merge` has an --out of its own. The help says so instead.
  sweep_out.flag = {"--out,-o",
                    "REQUIRED (but with merge): output folder: sweep.json, sweep.csv, sweep.md and trials/ (a rerun "
                    "reuses finished trials)"};
  return {
      {"simulate", {&sim::simulate_section()}, {out_flag({"--out,-o", "output folder", kRequired}, FileKind::Folder)}},
      {"clean",
       {&data::clean_section(), &io::format_section()},
       {in_flag({"--input,-i", "raw log: canonical CSV, or an export read through --format", kRequired, false,
            PathCheck::FileOrFolder}),
        format_input(), out_flag({"--out,-o", "cleaned CSV to write", kRequired}), out("--out", FileKind::Provenance),
        report_output()}},
      {"segment",
       {&data::segment_section()},
       {in_flag({"--input,-i", "cleaned CSV", kRequired, false, PathCheck::File}),
        in_flag({"--transects", "manual transects JSON [[start_s, end_s], ...]; wins over automatic", kOptional, false,
            PathCheck::File}),
        out_flag({"--out,-o", "segmented CSV to write", kRequired}), out("--out", FileKind::Provenance), report_output()}},
      {"window",
       {&data::window_section()},
       {in_flag({"--input,-i", "segmented CSV (repeat for several trajectories)", kRequired, true, PathCheck::File}),
        out_flag({"--out,-o", "folder for train.safetensors, test.safetensors and report.json", kRequired},
            FileKind::Folder)}},
      // clean and segment go into the checkpoint: what a raw log must go through before the model.
      {"train",
       {&train::train_section(), &data::clean_section(), &data::segment_section()},
       {in_flag({"--data,-d", "folder written by `wavedir window`, or a train.safetensors file", kRequired, false,
            PathCheck::FileOrFolder},
           FileKind::TrainWindows),
        out_flag({"--out,-o", "checkpoint to write (.safetensors)", kRequired}), report_output(),
        out_flag({"--epochs-log", "write one JSON line per epoch here"})}},
      // --report is eval's own flag (it also takes the deprecated --out).
      {"eval",
       {&metrics::eval_section(), &io::format_section()},
       {models_input(),
        in_flag({"--data,-d", "TEST.safetensors, or one or more logs (CSV, or exports with --format)", kRequired, true,
            PathCheck::FileOrFolder}),
        format_input(), out("--report"), out_flag({"--predictions", "per-window predictions CSV"})}},
      // The tables are staged; every finished trial file stays where it is, so that a sweep
      // stopped by Ctrl-C (or killed on a cluster node) resumes from them (its window sets are
      // kept in memory, never written). --data and --input exclude each other (the command says).
      {"sweep",
       {&sweep_section(), &data::window_section(), &train::train_section(), &metrics::eval_section()},
       {in_flag({"--data,-d", "folder written by `wavedir window` (grids over train and eval keys only)", kOptional, false,
            PathCheck::Folder},
           FileKind::WindowFolder),
        in_flag({"--input,-i", "segmented CSV (repeat for several trajectories): windowed once per distinct window section",
            kOptional, true, PathCheck::File}),
        sweep_out, out_subfolder("trials", Survival::Finished)}},
      // merge copies the shards' trial files: copies go with a failed merge.
      {"sweep merge", {}, {in("shard"), merge_out, out_subfolder("trials", Survival::Never)}},
      {"compare",
       {&compare_section(), &train::train_section(), &metrics::eval_section()},
       {in_flag({"--data,-d", "folder written by `wavedir window` (train.safetensors, test.safetensors)", kRequired, false,
            PathCheck::Folder},
           FileKind::WindowFolder),
        out_flag({"--out,-o", "output folder: compare.json, compare.csv, compare.md and trials/ (a rerun reuses finished "
             "trials)", kRequired},
            FileKind::Folder),
        out_subfolder("trials", Survival::Finished)}},
      // --input "-" is standard input; --out absent: the predictions go to standard output.
      // predict adds its other flags itself (--input's default, --format's tie to --input).
      {"predict",
       {&metrics::eval_section(), &io::format_section()},
       {models_input(), in("--input"), in("--format"), out("--out"), out("--report")}},
      // --report is spectral's own flag (it also takes the deprecated --out).
      {"spectral",
       {&spectral::spectral_section(), &io::format_section()},
       {in_flag({"--input,-i", "log: canonical CSV, or an export read through --format", kRequired, false,
            PathCheck::FileOrFolder}),
        format_input(),
        in_flag({"--reference", "an instrument's own results to compare each window with (--reference-format)", false,
                 false, PathCheck::File}),
        in_flag({"--hull-table", "the hull's measured response functions, CSV (spectral.vessel.hull_response table, "
                 "docs/spectral.md)", false, false, PathCheck::File}),
        out("--report"), out_flag({"--series", "per-window CSV to write (needs spectral.window_s)"}),
        out_flag({"--spectrum", "directional spectrum S(f, theta) CSV to write (--method, docs/spectral.md)"})}},
      // With --update the baseline is written too, so it must be no other input (--new a.json
      // --baseline a.json --update would rewrite the report it reads).
      {"check --new",
       {},
       {in("--new"), in("--baseline"), out("--baseline (--update)"), in("--tolerances"), out("--report")}},
  };
}

}  // namespace

std::vector<const FileRole*> CommandSpec::surviving() const {
  std::vector<const FileRole*> out;
  for (const auto& role : files)
    if (role.survival == Survival::Finished) out.push_back(&role);
  return out;
}

const std::vector<CommandSpec>& command_specs() {
  static const std::vector<CommandSpec> specs = declare();
  return specs;
}

const CommandSpec& command_spec(const std::string& name) {
  for (const auto& spec : command_specs())
    if (spec.name == name) return spec;
  throw std::logic_error("command_spec: no command '" + name + "' is declared");
}

CommandFiles plan_command_files(const CommandSpec& spec, const std::string& config_path, const CommandPaths& paths) {
  std::set<std::string> declared;
  for (const auto& role : spec.files) declared.insert(role.option);
  for (const auto& [option, given] : paths)
    if (!declared.count(option))
      throw std::logic_error("plan_command_files: " + spec.name + " was given " + option + ", which it does not declare");

  CommandFiles files;
  files.plan.input("--config", config_path);
  const auto given = [&](const std::string& option) {
    const auto it = paths.find(option);
    return it == paths.end() ? std::vector<std::string>{} : it->second;
  };
  // A folder the command makes is removed whole on failure unless something in it survives.
  const auto survivors_inside = [&](const std::string& option) {
    for (const auto* role : spec.surviving())
      if (role->option == option) return true;
    return false;
  };
  for (const auto& role : spec.files) {
    for (const auto& path : given(role.option)) {
      if (path.empty()) continue;
      switch (role.kind) {
        case FileKind::File:
          if (role.output) files.plan.output_file(role.option, path);
          else files.plan.input(role.option, path);
          break;
        case FileKind::Provenance:
          files.plan.output_file(role.option + " (its provenance)", data::provenance_path(path));
          break;
        case FileKind::WindowFolder:
          files.plan.input(role.option, path + "/train.safetensors");
          files.plan.input(role.option, path + "/test.safetensors");
          break;
        case FileKind::TrainWindows:
          // The file train reads, so that --out beside it in the window folder is fine.
          files.plan.input(role.option, fs::is_directory(path) ? path + "/train.safetensors" : path);
          break;
        case FileKind::Folder:
          if (!role.output) {
            files.plan.input(role.option, path);
            break;
          }
          if (!role.staged.empty() && fs::is_directory(path)) {
            for (const auto& name : role.staged) files.plan.output_file(role.option, (fs::path(path) / name).string());
          } else {
            files.plan.output_folder(role.option, path);
          }
          files.folders.push_back({path, !survivors_inside(role.option)});
          files.output_folders.push_back(path);
          if (role.locked) files.locked.push_back(path);
          break;
        case FileKind::Subfolder:
          files.folders.push_back({(fs::path(path) / role.subfolder).string(), role.survival == Survival::Never});
          break;
      }
    }
  }
  return files;
}

}  // namespace wavedir::experiment
