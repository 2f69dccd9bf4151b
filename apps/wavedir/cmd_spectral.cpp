// spectral: the training-free first-order cross-spectral estimate (docs/spectral.md).
#include "commands.hpp"
#include "common.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/experiment/spectral_run.hpp"
#include "wavedir/spectral/spectral_params.hpp"

namespace wavedir::app {

void add_spectral_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, format, out, series, spectrum;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&spectral::spectral_section(), &io::format_section()};
  auto* cmd = app.add_subcommand("spectral", "training-free wave direction from the cross-spectra of heave and slopes or displacements");
  add_config_options(cmd, o->common, sections);
  add_param_alias(cmd, o->common, "--mode", "spectral.mode");
  add_param_alias(cmd, o->common, "--reference-dir", "spectral.reference_dir_deg");
  add_param_alias(cmd, o->common, "--method", "spectral.method");
  cmd->add_option("--input,-i", o->input, "log: canonical CSV, or an export read through --format")->required()->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for another export (configs/formats/)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "report JSON to write")->required();
  cmd->add_option("--series", o->series, "per-window CSV to write (needs spectral.window_s)");
  cmd->add_option("--spectrum", o->spectrum, "directional spectrum S(f, theta) CSV to write (--method, docs/spectral.md)");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    plan.input("--input", o->input);
    plan.input("--format", o->format);
    plan.output_file("--out", o->out);
    plan.output_file("--series", o->series);
    plan.output_file("--spectrum", o->spectrum);
    io::OutputTransaction outputs(plan);
    const auto result = experiment::run_spectral_command(config, o->input, o->format, {o->out, o->series, o->spectrum});
    outputs.commit();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
