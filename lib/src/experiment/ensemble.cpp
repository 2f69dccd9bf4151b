#include "wavedir/experiment/ensemble.hpp"

#include <cmath>
#include <string>

#include "wavedir/core/error.hpp"

namespace wavedir::experiment {

void check_ensemble_calibration(const metrics::EnsembleCalibration& calibration, std::size_t members, bool von_mises) {
  if (!calibration.given()) return;
  const std::string key = calibration.kappa_scale ? "/eval/ensemble/kappa_scale" : "/eval/ensemble/outlier";
  if (members < 2) throw ConfigError(key + ": calibrates an ensemble: give --model more than once");
  if (!von_mises)
    throw ConfigError(key + ": calibrates the concentrations of von_mises models; these were trained with train.loss \"mse\"");
}

MemberAnswer combine_answers(const MemberAnswer* members, std::size_t count, const metrics::EnsembleCalibration& calibration) {
  if (count == 1) return members[0];
  MemberAnswer out;
  const bool von_mises = !std::isnan(members[0].kappa);
  if (!von_mises) {
    out.kappa = std::nan("");
    for (std::size_t i = 0; i < count; ++i) {
      out.cos_pred += members[i].cos_pred / double(count);
      out.sin_pred += members[i].sin_pred / double(count);
    }
    return out;
  }
  double c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double norm = std::hypot(members[i].cos_pred, members[i].sin_pred);
    const double w = members[i].kappa / (norm > 0.0 ? norm : 1.0);
    c += w * members[i].cos_pred;
    s += w * members[i].sin_pred;
    out.kappa += members[i].kappa / double(count);
    out.outlier += members[i].outlier / double(count);
  }
  const double norm = std::hypot(c, s);
  out.cos_pred = norm > 0.0 ? c / norm : 1.0;
  out.sin_pred = norm > 0.0 ? s / norm : 0.0;
  out.kappa *= calibration.kappa_scale.value_or(1.0);
  if (calibration.outlier) out.outlier = *calibration.outlier;
  return out;
}

namespace {

const nlohmann::json& section(const models::CheckpointMeta& m, const std::string& key) {
  static const nlohmann::json none;
  const auto it = m.json_sections.find(key);
  return it == m.json_sections.end() ? none : it->second;
}

nlohmann::json resample_of(const models::CheckpointMeta& m) {
  const auto& info = section(m, "windows_info");
  return info.is_object() && info.contains("resample") ? info.at("resample") : nlohmann::json();
}

}  // namespace

void check_ensemble(const std::vector<std::string>& paths, const std::vector<models::CheckpointMeta>& metas) {
  const auto& first = metas.front();
  for (std::size_t k = 1; k < metas.size(); ++k) {
    const auto& m = metas[k];
    std::string differs;
    if (m.n != first.n) differs = "n";
    else if (m.rate_hz != first.rate_hz) differs = "rate_hz";
    else if (m.feature_names != first.feature_names) differs = "the features";
    else if (m.model.value("loss", "mse") != first.model.value("loss", "mse")) differs = "the loss";
    else if (resample_of(m) != resample_of(first)) differs = "the resampling (window.rate_hz)";
    else
      for (const char* key : {"standardization", "clean_config", "segment_config", "window_config"})
        if (differs.empty() && section(m, key) != section(first, key)) differs = std::string("its ") + key;
    if (!differs.empty())
      throw DataError(paths[k] + ": an ensemble's members must read the same windows, and this checkpoint differs from " +
                      paths[0] + " in " + differs);
  }
}

metrics::EvalSamples combine_samples(const std::vector<metrics::EvalSamples>& members,
                                     const metrics::EnsembleCalibration& calibration) {
  metrics::EvalSamples out = members.front();
  if (members.size() == 1) return out;
  const bool von_mises = !out.kappa.empty();
  std::vector<MemberAnswer> answers(members.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t k = 0; k < members.size(); ++k) {
      const auto& m = members[k];
      answers[k] = {m.cos_pred[i], m.sin_pred[i], von_mises ? m.kappa[i] : std::nan(""), m.outlier};
    }
    const auto a = combine_answers(answers.data(), answers.size(), calibration);
    out.cos_pred[i] = a.cos_pred;
    out.sin_pred[i] = a.sin_pred;
    if (von_mises) {
      out.kappa[i] = a.kappa;
      out.outlier = a.outlier;  // the same for every window: the members' mean, or the calibration's
    }
  }
  return out;
}

}  // namespace wavedir::experiment
