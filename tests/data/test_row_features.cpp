// data::RowFeatures: each feature's derivation from one row and alt's window rule, by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wavedir/data/row_features.hpp"

using namespace wavedir::data;

namespace {

// A column lookup over `columns` that throws naming a missing one, recording every request.
struct Lookup {
  std::vector<std::string> columns, asked;
  int operator()(const std::string& name) {
    asked.push_back(name);
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return static_cast<int>(c);
    throw std::runtime_error("no column " + name);
  }
};

}  // namespace

TEST_CASE("row features: columns, speed from the velocity, and clean's columns read from a cleaned log", "[row_features]") {
  Lookup lookup{{"time", "alt", "north_vel", "east_vel", "yaw", "yaw_sine"}, {}};
  const RowFeatures features({"alt", "speed", "yaw_sine"}, RowFeatures::Input::Cleaned, std::ref(lookup));
  CHECK(lookup.asked == std::vector<std::string>{"alt", "north_vel", "east_vel", "yaw_sine"});
  CHECK(features.columns_read() == std::vector<int>{1, 2, 3, 5});
  const double row[] = {0.0, 12.5, 3.0, -4.0, 0.5, 0.25};
  double out[3];
  features.compute(row, nullptr, out);
  CHECK(out[0] == 12.5);
  CHECK(out[1] == 5.0);   // hypot(3, -4)
  CHECK(out[2] == 0.25);  // as the cleaned log holds it, not sin(0.5)
  CHECK(features.window_demeaned() == 0);
  CHECK(features.inputs_text(0) == "column 'alt'");
  CHECK(features.inputs_text(1) == "from north_vel, east_vel");
}

TEST_CASE("row features: a raw row's sin/cos from the angle, the quaternion from the cleaner's", "[row_features]") {
  Lookup lookup{{"time", "pitch", "w_quat", "x_quat", "y_quat", "z_quat"}, {}};
  const RowFeatures features({"pitch_sine", "pitch_cosine", "x_quat"}, RowFeatures::Input::Raw, std::ref(lookup), true);
  CHECK(lookup.asked == std::vector<std::string>{"pitch", "pitch"});
  const double row[] = {0.0, 0.5, 0.5, 0.5, 0.5, 0.5};
  const double continuous[] = {-0.5, -0.5, -0.5, -0.5};  // the cleaner negated the row's quaternion
  double out[3];
  features.compute(row, continuous, out);
  CHECK(out[0] == std::sin(0.5));
  CHECK(out[1] == std::cos(0.5));
  CHECK(out[2] == -0.5);
  CHECK(features.window_demeaned() == -1);
  // Without a continuous quaternion the column is read as it is.
  Lookup plain{{"time", "x_quat"}, {}};
  const RowFeatures raw_column({"x_quat"}, RowFeatures::Input::Raw, std::ref(plain), false);
  CHECK(plain.asked == std::vector<std::string>{"x_quat"});
}

TEST_CASE("row features: a missing column is the lookup's error", "[row_features]") {
  Lookup lookup{{"time", "north_vel"}, {}};
  CHECK_THROWS_WITH(RowFeatures({"speed"}, RowFeatures::Input::Cleaned, std::ref(lookup)), "no column east_vel");
}

TEST_CASE("row features: the input named for a non-finite feature", "[row_features]") {
  Lookup lookup{{"north_vel", "east_vel", "alt"}, {}};
  const RowFeatures features({"speed", "alt"}, RowFeatures::Input::Cleaned, std::ref(lookup));
  const double nan = std::nan("");
  const double a[] = {nan, 1.0, nan};
  CHECK(features.nonfinite_input(a, 0) == 0);
  CHECK(features.nonfinite_input(a, 1) == 2);
  const double b[] = {1.0, nan, 1.0};
  CHECK(features.nonfinite_input(b, 0) == 1);
  const double huge[] = {1e308, 1e308, 1.0};  // both finite, the speed overflows: the last input
  CHECK(features.nonfinite_input(huge, 0) == 1);
}

TEST_CASE("row features: alt's rule on a 3-row window, the deviation from the window's own mean", "[row_features][causal]") {
  // Input rows' alt 10, 11, 15: window mean 12, deviations -2, -1, 3; with the statistics'
  // mean 0.5 and std 2: (-2 - 0.5) / 2 = -1.25, -0.75, 1.25.
  const std::vector<double> alt = {10.0, 11.0, 15.0};
  const double m = RowFeatures::window_mean([&](std::size_t k) { return alt[k]; }, alt.size());
  CHECK(m == 12.0);
  const double expect[] = {-1.25, -0.75, 1.25};
  for (std::size_t k = 0; k < 3; ++k) CHECK(RowFeatures::standardized_deviation(alt[k], m, 0.5, 0.5) == float(expect[k]));
  CHECK(RowFeatures::standardized(15.0, 12.0, 0.5) == 1.5f);
  CHECK(RowFeatures::window_demeaned_index({"yaw", "roll", "alt"}) == 2);
  CHECK(RowFeatures::window_demeaned_index({"yaw"}) == -1);
}
