#include "wavedir/data/row_features.hpp"

#include <algorithm>
#include <cmath>

namespace wavedir::data {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "yaw" for "yaw_sine" or "yaw_cosine" (and roll, pitch): the columns clean derives from an angle.
std::string angle_of(const std::string& name) {
  for (const char* base : {"yaw", "roll", "pitch"}) {
    const std::string b = base;
    if (name == b + "_sine" || name == b + "_cosine") return b;
  }
  return "";
}

int quaternion_component(const std::string& name) {
  const char* quat[] = {"w_quat", "x_quat", "y_quat", "z_quat"};
  for (int j = 0; j < 4; ++j)
    if (name == quat[j]) return j;
  return -1;
}

}  // namespace

RowFeatures::RowFeatures(const std::vector<std::string>& features, Input input,
                         const std::function<int(const std::string&)>& require_column, bool continuous_quaternion) {
  for (std::size_t f = 0; f < features.size(); ++f) {
    const std::string& name = features[f];
    Source s;
    const std::string angle = input == Input::Raw ? angle_of(name) : "";
    const int quat = input == Input::Raw && continuous_quaternion ? quaternion_component(name) : -1;
    if (name == "speed") {
      // The horizontal speed, from the velocity: no log has the column.
      s.kind = Kind::Speed;
      s.column = require_column("north_vel");
      s.second = require_column("east_vel");
    } else if (!angle.empty()) {
      // Derived from the angle, as clean derives them (a raw row's columns of that name, if
      // any, are not clean's).
      s.kind = ends_with(name, "_sine") ? Kind::Sin : Kind::Cos;
      s.column = require_column(angle);
      s.column_name = angle;
    } else if (quat >= 0) {
      s.kind = Kind::Quat;
      s.second = quat;
    } else {
      s.column = require_column(name);
      s.column_name = name;
    }
    for (int c : {s.column, s.kind == Kind::Speed ? s.second : -1})
      if (c >= 0) columns_.push_back(c);
    sources_.push_back(s);
  }
  window_demeaned_ = window_demeaned_index(features);
  std::sort(columns_.begin(), columns_.end());
  columns_.erase(std::unique(columns_.begin(), columns_.end()), columns_.end());
}

int RowFeatures::window_demeaned_index(const std::vector<std::string>& features) {
  // alt's value depends on the window's rows, not on one row (feature definition version 2).
  const auto it = std::find(features.begin(), features.end(), "alt");
  return it == features.end() ? -1 : static_cast<int>(it - features.begin());
}

void RowFeatures::compute(const double* row, const double* quaternion, double* out) const {
  for (std::size_t f = 0; f < sources_.size(); ++f) {
    const Source& s = sources_[f];
    switch (s.kind) {
      case Kind::Column: out[f] = row[s.column]; break;
      case Kind::Sin: out[f] = std::sin(row[s.column]); break;
      case Kind::Cos: out[f] = std::cos(row[s.column]); break;
      case Kind::Speed: out[f] = std::hypot(row[s.column], row[s.second]); break;
      case Kind::Quat: out[f] = quaternion[s.second]; break;
    }
  }
}

std::string RowFeatures::inputs_text(std::size_t f) const {
  const Source& s = sources_.at(f);
  switch (s.kind) {
    case Kind::Column: return "column '" + s.column_name + "'";
    case Kind::Sin:
    case Kind::Cos: return "from " + s.column_name;
    case Kind::Speed: return "from north_vel, east_vel";
    case Kind::Quat: return "from the quaternion";
  }
  return "";
}

int RowFeatures::nonfinite_input(const double* row, std::size_t f) const {
  const Source& s = sources_.at(f);
  if (s.kind != Kind::Speed) return s.column;
  return std::isfinite(row[s.column]) ? s.second : s.column;  // both finite: the speed overflowed
}

}  // namespace wavedir::data
