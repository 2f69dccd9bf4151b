#include "wavedir/experiment/sections.hpp"

#include "wavedir/data/clean.hpp"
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

std::vector<const params::Section*> all_sections() {
  return {&sim::simulate_section(), &data::clean_section(), &data::segment_section(), &data::window_section(), &train::train_section(), &metrics::eval_section(),
          &compare_section(), &sweep_section(), &spectral::spectral_section(), &io::format_section()};
}

void check_across_sections(const nlohmann::json& resolved) {
  if (resolved.contains("sweep") && !resolved["sweep"].value("grid", nlohmann::json::object()).empty())
    (void)read_sweep_config(resolved["sweep"], {&data::window_section(), &train::train_section(), &metrics::eval_section()});
  if (resolved.contains("compare"))
    (void)read_compare_config(resolved["compare"], resolved.value("train", nlohmann::json::object()));
}

}  // namespace wavedir::experiment
