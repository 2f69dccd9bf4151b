// The baseline models (mlp, cnn, ...): parameter tables, factory defaults, whole-model gradients
// with the MSE loss against central differences (double), and batch independence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "../nn/gradcheck.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/models/model.hpp"
#include "wavedir/models/registry.hpp"
#include "wavedir/nn/loss.hpp"

using namespace wavedir;
using namespace wavedir::models;

namespace {

// Every parameter's gradient of L = MSE(model(x), y) against central differences.
void check_model_gradients(const nlohmann::json& config, std::uint64_t seed, double scale = 1.0) {
  auto m = make_model<double>(config, seed);
  for (Index i = 0; i < m->num_params(); ++i) m->params()[i] *= scale;
  const Index B = 3;
  Rng rng(seed + 100);
  auto x = gradcheck::random_vector(std::size_t(B * m->steps() * m->features()), rng);
  auto y = gradcheck::random_vector(std::size_t(2 * B), rng);
  auto loss = [&] { return nn::mse_forward(m->forward(x.data(), B), y.data(), 2 * B); };
  std::vector<double> dout(std::size_t(2 * B));
  nn::mse_backward(dout.data(), m->forward(x.data(), B), y.data(), 2 * B);
  m->zero_grad();
  m->backward(dout.data());
  for (const auto& e : m->parameter_table()) {
    std::vector<double> analytic(m->grads() + e.offset, m->grads() + e.offset + e.size);
    gradcheck::check(config.at("type").get<std::string>() + " " + e.name, m->params() + e.offset, std::size_t(e.size),
                     analytic, loss);
  }
}

// The same with the von Mises loss: every parameter's gradient of its NLL, the head 3 wide.
void check_von_mises_gradients(nlohmann::json config, std::uint64_t seed) {
  config["loss"] = "von_mises";
  auto m = make_model<double>(config, seed);
  const Index B = 3;
  Rng rng(seed + 200);
  auto x = gradcheck::random_vector(std::size_t(B * m->steps() * m->features()), rng);
  std::vector<double> y(std::size_t(2 * B));
  for (Index b = 0; b < B; ++b) {
    const double theta = rng.uniform(-3.0, 3.0);
    y[std::size_t(2 * b)] = std::cos(theta);
    y[std::size_t(2 * b + 1)] = std::sin(theta);
  }
  auto loss = [&] { return nn::von_mises_forward(m->forward(x.data(), B), y.data(), B); };
  std::vector<double> dout(std::size_t(3 * B));
  nn::von_mises_backward(dout.data(), m->forward(x.data(), B), y.data(), B);
  m->zero_grad();
  m->backward(dout.data());
  for (const auto& e : m->parameter_table()) {
    std::vector<double> analytic(m->grads() + e.offset, m->grads() + e.offset + e.size);
    gradcheck::check(config.at("type").get<std::string>() + " (von_mises) " + e.name, m->params() + e.offset,
                     std::size_t(e.size), analytic, loss);
  }
}

void check_batch_independence(const nlohmann::json& config, double margin = 1e-5) {
  auto m = make_model<float>(config, 3);
  const Index B = 5, W = m->steps() * m->features();
  Rng rng(4);
  std::vector<float> x(std::size_t(B * W));
  for (auto& v : x) v = float(rng.normal());
  const float* out = m->forward(x.data(), B);
  const std::vector<float> batched(out, out + 2 * B);
  for (Index b = 0; b < B; ++b) {
    const float* one = m->forward(x.data() + b * W, 1);
    CHECK(one[0] == Approx(batched[std::size_t(2 * b)]).margin(margin));
    CHECK(one[1] == Approx(batched[std::size_t(2 * b + 1)]).margin(margin));
  }
}

std::vector<std::pair<std::string, std::vector<std::int64_t>>> table_of(const Model<float>& m) {
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> t;
  for (const auto& e : m.parameter_table()) t.emplace_back(e.name, e.shape);
  return t;
}

}  // namespace

TEST_CASE("the MLP has PyTorch's keys and the 2 x 64 default", "[models][mlp]") {
  auto m = make_model<float>({{"type", "mlp"}, {"features", 26}, {"steps", 9}});
  const std::vector<std::pair<std::string, std::vector<std::int64_t>>> expected = {
      {"layers.0.weight", {64, 234}}, {"layers.0.bias", {64}}, {"layers.1.weight", {64, 64}},
      {"layers.1.bias", {64}},        {"head.weight", {2, 64}}, {"head.bias", {2}}};
  CHECK(table_of(*m) == expected);
  CHECK(m->config()["units"] == nlohmann::json::array({64, 64}));
  CHECK(m->macs_per_window() == 234.0 * 64 + 64 * 64 + 128);
  // Bounds: 1/sqrt(fan_in) per layer.
  double max0 = 0, max2 = 0;
  for (Index i = 0; i < 64 * 234; ++i) max0 = std::max(max0, std::abs(double(m->params()[i])));
  const auto& head = m->parameter("head.weight");
  for (Index i = 0; i < head.size; ++i) max2 = std::max(max2, std::abs(double(m->params()[head.offset + i])));
  CHECK(max0 <= 1 / std::sqrt(234.0));
  CHECK(max0 > 0.9 / std::sqrt(234.0));
  CHECK(max2 <= 1 / std::sqrt(64.0));
  CHECK_THROWS_AS(make_model<float>({{"type", "mlp"}, {"features", 26}, {"steps", 9}, {"units", {64, 0}}}), ConfigError);
}

TEST_CASE("the MLP's gradients match central differences", "[models][mlp]") {
  check_model_gradients({{"type", "mlp"}, {"features", 3}, {"steps", 4}, {"units", {5, 4}}}, 1, 2.0);
  check_model_gradients({{"type", "mlp"}, {"features", 3}, {"steps", 2}, {"units", {3}}}, 2, 2.0);
  check_batch_independence({{"type", "mlp"}, {"features", 4}, {"steps", 3}});
}

// The spectral input (models/spectral_input.hpp) is a fixed stage under the MLP's layers: 30 s
// windows at 5 Hz of four features, two bands (15 inputs to the first layer).
namespace {
nlohmann::json spectral_mlp_config() {
  return {{"type", "mlp"},
          {"features", 4},
          {"steps", 150},
          {"units", {5, 4}},
          {"input", "spectral"},
          {"bands_hz", {0.1, 0.2, 0.4}},
          {"window",
           {{"names", {"speed", "heave_motion", "pitch_sine", "roll_sine"}},
            {"mean", {1.0, 0.0, 0.0, 0.0}},
            {"std", {0.5, 0.3, 0.05, 0.08}},
            {"rate_hz", 5.0}}}};
}
}  // namespace

TEST_CASE("the MLP on spectral input: its first layer reads the features, gradients match central differences",
          "[models][mlp][spectral]") {
  auto m = make_model<float>(spectral_mlp_config(), 1);
  CHECK(m->parameter("layers.0.weight").shape == std::vector<std::int64_t>{5, 15});
  CHECK(m->config().at("input") == "spectral");
  CHECK(m->config().at("window").at("rate_hz") == 5.0);
  check_model_gradients(spectral_mlp_config(), 3, 2.0);
  check_von_mises_gradients(spectral_mlp_config(), 47);
  check_batch_independence(spectral_mlp_config());
  // Without the windows' description (a sweep's probe): refused, saying why.
  auto bare = spectral_mlp_config();
  bare.erase("window");
  CHECK_THROWS_WITH(make_model<float>(bare), Catch::Contains("train takes from the window file"));
}

TEST_CASE("the CNN has PyTorch's keys and the 32, 64 channel default", "[models][cnn]") {
  auto m = make_model<float>({{"type", "cnn"}, {"features", 26}, {"steps", 9}});
  const std::vector<std::pair<std::string, std::vector<std::int64_t>>> expected = {
      {"convs.0.weight", {32, 26, 3}}, {"convs.0.bias", {32}}, {"convs.1.weight", {64, 32, 3}},
      {"convs.1.bias", {64}},          {"head.weight", {2, 64}}, {"head.bias", {2}}};
  CHECK(table_of(*m) == expected);
  CHECK(m->macs_per_window() == 9.0 * (32 * 78 + 64 * 96) + 128);
  CHECK_THROWS_AS(make_model<float>({{"type", "cnn"}, {"features", 26}, {"steps", 9}, {"kernel", 2}}), ConfigError);
}

TEST_CASE("the CNN's gradients match central differences", "[models][cnn]") {
  check_model_gradients({{"type", "cnn"}, {"features", 3}, {"steps", 5}, {"channels", {4, 3}}}, 3, 2.0);
  check_model_gradients({{"type", "cnn"}, {"features", 2}, {"steps", 4}, {"channels", {3}}, {"kernel", 5}}, 4, 2.0);
  check_batch_independence({{"type", "cnn"}, {"features", 4}, {"steps", 6}, {"channels", {8, 5}}});
}

TEST_CASE("the mLSTM has the twin's keys and hidden 20, 1 layer by default", "[models][mlstm]") {
  auto m = make_model<float>({{"type", "mlstm"}, {"features", 26}, {"steps", 9}});
  const std::vector<std::pair<std::string, std::vector<std::int64_t>>> expected = {
      {"cells.0.wmx.weight", {20, 26}}, {"cells.0.wmh.weight", {20, 20}}, {"cells.0.wx.weight", {80, 26}},
      {"cells.0.wx.bias", {80}},        {"cells.0.wm.weight", {80, 20}},  {"head.weight", {2, 20}},
      {"head.bias", {2}}};
  CHECK(table_of(*m) == expected);
  // The peer's count: T (F H + H H + F 4H + H 4H) + 2H.
  CHECK(m->macs_per_window() == 9.0 * (26 * 20 + 400 + 26 * 80 + 20 * 80) + 40);
}

TEST_CASE("the mLSTM's gradients match central differences", "[models][mlstm]") {
  check_model_gradients({{"type", "mlstm"}, {"features", 3}, {"steps", 4}, {"hidden", 4}, {"layers", 2}}, 5, 2.0);
  check_model_gradients({{"type", "mlstm"}, {"features", 2}, {"steps", 1}, {"hidden", 3}, {"layers", 1}}, 6, 2.0);
  check_batch_independence({{"type", "mlstm"}, {"features", 5}, {"steps", 6}, {"hidden", 7}, {"layers", 2}});
}

TEST_CASE("the Transformer has nn.TransformerEncoderLayer's keys and the d 32, 4 heads, ff 64 default", "[models][transformer]") {
  auto m = make_model<float>({{"type", "transformer"}, {"features", 26}, {"steps", 9}});
  const auto t = table_of(*m);
  REQUIRE(t.size() == 16);
  CHECK(t[0] == std::make_pair(std::string("embed.weight"), std::vector<std::int64_t>{32, 26}));
  CHECK(t[2] == std::make_pair(std::string("enc.layers.0.self_attn.in_proj_weight"), std::vector<std::int64_t>{96, 32}));
  CHECK(t[6] == std::make_pair(std::string("enc.layers.0.linear1.weight"), std::vector<std::int64_t>{64, 32}));
  CHECK(t[13] == std::make_pair(std::string("enc.layers.0.norm2.bias"), std::vector<std::int64_t>{32}));
  CHECK(m->config()["heads"] == 4);
  CHECK_THROWS_AS(make_model<float>({{"type", "transformer"}, {"features", 26}, {"steps", 9}, {"heads", 5}}), ConfigError);
}

TEST_CASE("the Transformer's gradients match central differences", "[models][transformer]") {
  check_model_gradients({{"type", "transformer"}, {"features", 3}, {"steps", 4}, {"d_model", 4}, {"heads", 2}, {"ff", 5},
                         {"layers", 2}}, 7, 1.5);
  check_batch_independence({{"type", "transformer"}, {"features", 5}, {"steps", 6}, {"d_model", 8}, {"heads", 2}, {"ff", 6}});
}

// The linear regression baseline: PyTorch's keys, nn.Linear's initialization bounds. Its PyTorch
// twin is checked with every registered type (test_baselines_fixture.cpp).
TEST_CASE("the linear model is one nn.Linear over the flattened window", "[models][linear]") {
  auto m = make_model<float>({{"type", "linear"}, {"features", 26}, {"steps", 9}}, 3);
  REQUIRE(m->parameter_table().size() == 2);
  CHECK(m->parameter_table()[0].name == "head.weight");
  CHECK(m->parameter_table()[0].shape == std::vector<std::int64_t>{2, 234});
  CHECK(m->parameter_table()[1].name == "head.bias");
  CHECK(m->config() == nlohmann::json{{"type", "linear"}, {"features", 26}, {"steps", 9}});
  CHECK(m->macs_per_window() == 2.0 * 234);
  CHECK(find_model_type("linear").label == "Linear");
  double max_abs = 0;
  for (Index i = 0; i < m->num_params(); ++i) max_abs = std::max(max_abs, std::abs(double(m->params()[i])));
  CHECK(max_abs <= 1 / std::sqrt(234.0));
  CHECK(max_abs > 0.9 / std::sqrt(234.0));
}

TEST_CASE("the linear model's gradients match central differences", "[models][linear]") {
  check_model_gradients({{"type", "linear"}, {"features", 3}, {"steps", 4}}, 1);
  check_batch_independence({{"type", "linear"}, {"features", 4}, {"steps", 3}}, 1e-6);
}

TEST_CASE("every model's gradients with the von Mises loss match central differences", "[models][loss]") {
  check_von_mises_gradients({{"type", "lstm"}, {"features", 3}, {"steps", 4}, {"hidden", 4}, {"layers", 2}}, 41);
  check_von_mises_gradients({{"type", "mlstm"}, {"features", 3}, {"steps", 4}, {"hidden", 4}}, 42);
  check_von_mises_gradients({{"type", "mlp"}, {"features", 3}, {"steps", 4}, {"units", {5, 4}}}, 43);
  check_von_mises_gradients({{"type", "cnn"}, {"features", 3}, {"steps", 5}, {"channels", {4, 3}}, {"kernel", 3}}, 44);
  check_von_mises_gradients({{"type", "transformer"}, {"features", 3}, {"steps", 4}, {"d_model", 4}, {"heads", 2}, {"ff", 6}}, 45);
  check_von_mises_gradients({{"type", "linear"}, {"features", 3}, {"steps", 4}}, 46);
}
