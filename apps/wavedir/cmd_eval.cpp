// eval: a checkpoint scored on windows or raw logs (docs/design.md §8).
#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/experiment/eval_run.hpp"

namespace wavedir::app {

void add_eval_command(CLI::App& app) {
  struct Options {
    CommonOptions common;  // its files: the flags declared with the command, added by the driver
    ReportFlag report;
    bool causal = false;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("eval");
  auto* cmd = add_command(app, spec, "evaluate a model on a window file or on raw/cleaned logs", o->common);
  add_report_flag(cmd, o->report, "REQUIRED: report JSON to write");
  cmd->add_flag("--causal", o->causal,
                 "score raw logs as `wavedir predict` streams them: causal cleaning, no segmentation, steady rows only");
  add_param_alias(cmd, o->common, "--reference-dir", "eval.reference_dir_deg");
  add_param_alias(cmd, o->common, "--smooth", "eval.smooth_s");
  cmd->callback([o, &spec] {
    check_report_flag(o->report, "eval", true);
    const auto& f = o->common.files;
    run_command(
        spec, o->common,
        [&](const nlohmann::json& config) {
          return experiment::run_eval_command(f.paths("--model"), f.paths("--data"), f.path("--format"), config,
                                              {o->report.path, f.path("--predictions")}, o->causal)
              .to_report();
        },
        {{"--report", {o->report.path}}});
  });
}

}  // namespace wavedir::app
