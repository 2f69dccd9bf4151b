#include "wavedir/core/duration_text.hpp"

#include <cmath>
#include <cstdio>

namespace wavedir {

std::string duration_text(double seconds) {
  char text[48];
  if (!std::isfinite(seconds) || seconds < 0.0) return "? s";
  if (seconds < 1.0) {
    std::snprintf(text, sizeof text, "%.3f s", seconds);
  } else if (seconds < 10.0) {
    std::snprintf(text, sizeof text, "%.2f s", seconds);
  } else if (seconds < 100.0) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 3600.0) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else {
    const long minutes = std::lround(seconds / 60.0);
    std::snprintf(text, sizeof text, "%ld h %02ld min", minutes / 60, minutes % 60);
  }
  return text;
}

}  // namespace wavedir
