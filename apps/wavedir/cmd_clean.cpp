// clean: the first stage of the data pipeline (docs/design.md §4).
#include "commands.hpp"
#include "common.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/experiment/stage_runs.hpp"

namespace wavedir::app {

void add_clean_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, format, out, report;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&data::clean_section(), &io::format_section()};
  auto* cmd = app.add_subcommand("clean", "drop bad rows and stationary periods, add sin/cos of the Euler angles");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--input,-i", o->input, "raw log: canonical CSV, or an export read through --format")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for another export (configs/formats/)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "cleaned CSV to write")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    plan.input("--input", o->input);
    plan.input("--format", o->format);
    plan.output_file("--out", o->out);
    plan.output_file("--out (its provenance)", data::provenance_path(o->out));
    plan.output_file("--report", o->report);
    io::OutputTransaction outputs(plan);
    const auto result = experiment::run_clean_command(config, o->input, o->format, o->out, o->report);
    outputs.commit();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
