// The ensemble's combination (experiment/ensemble.hpp) against hand-computed values: von Mises
// members weigh in by their concentrations, the calibration scales the mean concentration and
// sets the outlier share without moving the direction; mse members average their outputs.
#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/core/error.hpp"
#include "wavedir/experiment/ensemble.hpp"

using namespace wavedir;
using namespace wavedir::experiment;

TEST_CASE("von Mises members combine by their concentrations and the calibration scales the mean", "[experiment][ensemble]") {
  // Members at 0 and 90 deg with kappa 1 and 3, outlier shares 0.1 and 0.3: the direction is
  // atan2(3, 1) = 71.565 deg, the concentration (1 + 3) / 2 = 2, the outlier share 0.2.
  const MemberAnswer members[] = {{1.0, 0.0, 1.0, 0.1}, {0.0, 1.0, 3.0, 0.3}};
  const auto plain = combine_answers(members, 2);
  CHECK(std::atan2(plain.sin_pred, plain.cos_pred) == Approx(std::atan2(3.0, 1.0)).margin(1e-15));
  CHECK(plain.kappa == Approx(2.0));
  CHECK(plain.outlier == Approx(0.2));
  metrics::EnsembleCalibration calibration;
  calibration.kappa_scale = 1.5;
  calibration.outlier = 0.05;
  const auto calibrated = combine_answers(members, 2, calibration);
  CHECK(calibrated.cos_pred == plain.cos_pred);
  CHECK(calibrated.sin_pred == plain.sin_pred);
  CHECK(calibrated.kappa == Approx(3.0));
  CHECK(calibrated.outlier == 0.05);
  // The scale alone keeps the members' mean outlier share.
  metrics::EnsembleCalibration scale_only;
  scale_only.kappa_scale = 0.5;
  CHECK(combine_answers(members, 2, scale_only).kappa == Approx(1.0));
  CHECK(combine_answers(members, 2, scale_only).outlier == Approx(0.2));
}

TEST_CASE("mse members average their outputs", "[experiment][ensemble]") {
  const MemberAnswer members[] = {{1.0, 0.0, std::nan(""), 0.0}, {0.0, 0.5, std::nan(""), 0.0}};
  const auto a = combine_answers(members, 2);
  CHECK(a.cos_pred == Approx(0.5));
  CHECK(a.sin_pred == Approx(0.25));
  CHECK(std::isnan(a.kappa));
}

TEST_CASE("an ensemble calibration is refused for one model or for mse models, naming the key", "[experiment][ensemble]") {
  metrics::EnsembleCalibration calibration;
  CHECK_NOTHROW(check_ensemble_calibration(calibration, 1, false));  // nothing given: nothing to check
  calibration.outlier = 0.1;
  CHECK_THROWS_WITH(check_ensemble_calibration(calibration, 1, true), Catch::Contains("/eval/ensemble/outlier") && Catch::Contains("more than once"));
  calibration.kappa_scale = 2.0;
  CHECK_THROWS_AS(check_ensemble_calibration(calibration, 2, false), ConfigError);
  CHECK_THROWS_WITH(check_ensemble_calibration(calibration, 2, false), Catch::Contains("/eval/ensemble/kappa_scale") && Catch::Contains("mse"));
  CHECK_NOTHROW(check_ensemble_calibration(calibration, 3, true));
}
