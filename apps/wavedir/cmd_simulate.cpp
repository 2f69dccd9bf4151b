// simulate: physically based labelled USV logs (issue 3, DESIGN.md §6).
#include <chrono>

#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/sim/sim_params.hpp"
#include "wavedir/sim/simulate.hpp"

namespace wavedir::app {

void add_simulate_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("simulate", "simulate labelled USV logs in waves (one CSV per trajectory + truth.json)");
  add_config_options(cmd, o->common);
  cmd->add_option("--out,-o", o->out, "output folder")->required();
  cmd->callback([o] {
    const auto config = resolve_config({&sim::simulate_section()}, o->common);
    const auto sim_config = sim::sim_config_from_json(config["simulate"]);
    const auto start = std::chrono::steady_clock::now();
    ProgressBar bar("simulate", "rows");
    const auto result = sim::simulate(sim_config, [&](std::size_t done, std::size_t total) {
      bar.update(static_cast<std::int64_t>(done), static_cast<std::int64_t>(total));
    });
    bar.finish();
    OutputDir dir(o->out);
    sim::write_simulation(result, o->out, config["simulate"]);
    io::Report report("simulate");
    report.set_config(config);
    report.set_seed(config["simulate"]["seed"].get<std::uint64_t>());
    if (config["simulate"].contains("threads")) report.set_threads(config["simulate"]["threads"].get<int>());
    nlohmann::json files = nlohmann::json::array();
    for (const auto& t : result.trajectories)
      files.push_back({{"file", t.name + ".csv"}, {"rows", t.log.rows()}, {"duration_s", t.duration_s},
                       {"faults", t.faults.size()}});
    report.results() = {{"trajectories", files}, {"rows", result.total_rows()}, {"truth", o->out + "/truth.json"}};
    report.timings()["total_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.write(o->out + "/report.json");
    dir.keep();
    print_result(report.to_json());
  });
}

}  // namespace wavedir::app
