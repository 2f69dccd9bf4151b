// segment: cuts a cleaned log into transects (docs/design.md §4).
#include "commands.hpp"
#include "common.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/experiment/stage_runs.hpp"

namespace wavedir::app {

void add_segment_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, transects, out, report;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&data::segment_section()};
  auto* cmd = app.add_subcommand("segment", "cut a cleaned log into transects (straight runs at a steady heading)");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--input,-i", o->input, "cleaned CSV")->required()->check(CLI::ExistingFile);
  cmd->add_option("--transects", o->transects, "manual transects JSON [[start_s, end_s], ...]; wins over automatic")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "segmented CSV to write")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    plan.input("--input", o->input);
    plan.input("--transects", o->transects);
    plan.output_file("--out", o->out);
    plan.output_file("--out (its provenance)", data::provenance_path(o->out));
    plan.output_file("--report", o->report);
    io::OutputTransaction outputs(plan);
    const auto result = experiment::run_segment_command(config, o->input, o->transects, o->out, o->report);
    outputs.commit();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
