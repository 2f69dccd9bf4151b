#include "wavedir/metrics/samples.hpp"

#include <cmath>
#include <string>

#include "wavedir/core/error.hpp"

namespace wavedir::metrics {

void EvalSamples::check() const {
  const std::size_t n = size();
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"cos_pred", &cos_pred}, {"sin_pred", &sin_pred}, {"cos_true", &cos_true},
      {"sin_true", &sin_true}, {"yaw", &yaw},           {"time", &time}};
  for (const auto& [name, values] : arrays) {
    if (values->size() != n) {
      throw DataError(std::string("evaluation samples: ") + name + " has " + std::to_string(values->size()) +
                      " values, cos_pred has " + std::to_string(n));
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite((*values)[i])) {
        throw DataError(std::string("evaluation samples: ") + name + "[" + std::to_string(i) + "] is not finite");
      }
    }
  }
  if (!transect.empty() && transect.size() != n) {
    throw DataError("evaluation samples: transect has " + std::to_string(transect.size()) + " values, expected " +
                    std::to_string(n));
  }
  if (!trajectory.empty() && trajectory.size() != n) {
    throw DataError("evaluation samples: trajectory has " + std::to_string(trajectory.size()) + " values, expected " +
                    std::to_string(n));
  }
}

}  // namespace wavedir::metrics
