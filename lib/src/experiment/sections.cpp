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

}  // namespace wavedir::experiment
