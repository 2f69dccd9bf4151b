// spectral: the training-free first-order cross-spectral estimate (docs/spectral.md).
#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/experiment/spectral_run.hpp"

namespace wavedir::app {

void add_spectral_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, format, series, spectrum;
    ReportFlag report;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("spectral");
  auto* cmd = add_command(app, spec, "training-free wave direction from the cross-spectra of heave and slopes or displacements",
                          o->common);
  add_param_alias(cmd, o->common, "--mode", "spectral.mode");
  add_param_alias(cmd, o->common, "--reference-dir", "spectral.reference_dir_deg");
  add_param_alias(cmd, o->common, "--method", "spectral.method");
  cmd->add_option("--input,-i", o->input, "log: canonical CSV, or an export read through --format")->required()->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for another export (configs/formats/)")->check(CLI::ExistingFile);
  add_report_flag(cmd, o->report, "REQUIRED: report JSON to write");
  cmd->add_option("--series", o->series, "per-window CSV to write (needs spectral.window_s)");
  cmd->add_option("--spectrum", o->spectrum, "directional spectrum S(f, theta) CSV to write (--method, docs/spectral.md)");
  cmd->callback([o, &spec] {
    check_report_flag(o->report, "spectral", true);
    run_command(spec, o->common,
                {{"--input", {o->input}}, {"--format", {o->format}}, {"--report", {o->report.path}}, {"--series", {o->series}},
                 {"--spectrum", {o->spectrum}}},
                [&](const nlohmann::json& config) {
                  return experiment::run_spectral_command(config, o->input, o->format, {o->report.path, o->series, o->spectrum})
                      .to_report();
                });
  });
}

}  // namespace wavedir::app
