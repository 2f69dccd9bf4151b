// wavedir against PyTorch (tests/fixtures/torch_lstm.json, scripts/make_torch_fixtures.py):
// a 2-layer LSTM + head in float64 with given weights and inputs. The double build must match
// closely; the float build within docs/design.md §7's 1e-4 |b| + 1e-6.
#include <catch2/catch.hpp>

#include <fstream>

#include "../models/adam_drift.hpp"
#include "run_command.hpp"
#include "wavedir/models/lstm_model.hpp"
#include "wavedir/nn/loss.hpp"
#include "wavedir/train/adam.hpp"

using namespace wavedir;
using namespace wavedir::models;

namespace {

nlohmann::json fixture() {
  std::ifstream in(test::source_path("tests/fixtures/torch_lstm.json"));
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

std::vector<double> values(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

template <typename T>
void close(const char* what, const T* a, const std::vector<double>& b, double rel, double abs) {
  INFO(what);
  for (std::size_t i = 0; i < b.size(); ++i) {
    INFO("component " << i << ": wavedir " << double(a[i]) << ", torch " << b[i]);
    CHECK(std::abs(double(a[i]) - b[i]) <= rel * std::abs(b[i]) + abs);
  }
}

template <typename T>
void compare_with_torch(double rel, double abs) {
  const nlohmann::json fx = fixture();
  const nlohmann::json& cfg = fx.at("config");
  LstmModel<T> m(cfg.at("features"), cfg.at("steps"), cfg.at("hidden"), cfg.at("layers"));
  const Index B = fx.at("batch");
  REQUIRE(fx.at("params").size() == m.parameter_table().size());
  for (const auto& e : m.parameter_table()) {
    const nlohmann::json& p = fx.at("params").at(e.name);
    REQUIRE(p.at("shape").get<std::vector<std::int64_t>>() == e.shape);
    const auto data = p.at("data").get<std::vector<double>>();
    std::copy(data.begin(), data.end(), m.params() + e.offset);
  }
  const auto xd = fx.at("x").get<std::vector<double>>(), yd = fx.at("y").get<std::vector<double>>();
  const std::vector<T> x(xd.begin(), xd.end()), y(yd.begin(), yd.end());

  const T* out = m.forward(x.data(), B);
  close("output", out, fx.at("output").get<std::vector<double>>(), rel, abs);
  const double loss = nn::mse_forward(out, y.data(), 2 * B);
  CHECK(std::abs(loss - fx.at("loss").get<double>()) <= rel * fx.at("loss").get<double>() + abs);

  std::vector<T> dout(std::size_t(2 * B));
  nn::mse_backward(dout.data(), out, y.data(), 2 * B);
  m.zero_grad();
  m.backward(dout.data());
  for (const auto& e : m.parameter_table())
    close(("gradient of " + e.name).c_str(), m.grads() + e.offset, values(fx.at("grads").at(e.name)),
          rel, abs);

  const nlohmann::json& adam = fx.at("adam");
  train::Adam<T> opt(m.num_params(), train::AdamConfig{adam.at("lr").get<double>(), 0.9, 0.999, 1e-8, 0.0});
  test::AdamDriftBound drift(std::size_t(m.num_params()), adam.at("lr").get<double>(), 0.9, 0.999, 1e-8, rel, abs);
  for (int s = 0; s < adam.at("steps").get<int>(); ++s) {
    nn::mse_backward(dout.data(), m.forward(x.data(), B), y.data(), 2 * B);
    m.zero_grad();
    m.backward(dout.data());
    drift.step(m.grads());
    opt.step(m.params(), m.grads());
  }
  // Within the parameter's own tolerance plus how far Adam can carry the gradients' (adam_drift.hpp).
  for (const auto& e : m.parameter_table()) {
    const std::vector<double> b = values(adam.at("params").at(e.name));
    INFO("after Adam: " << e.name);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double got = double(m.params()[e.offset + Index(i)]), tol = rel * std::abs(b[i]) + abs + drift[std::size_t(e.offset) + i];
      INFO("component " << i << ": wavedir " << got << ", torch " << b[i] << ", tolerance " << tol);
      CHECK(std::abs(got - b[i]) <= tol);
    }
  }
}

}  // namespace

TEST_CASE("the double LSTM model reproduces PyTorch's outputs, gradients and Adam steps", "[models][torch]") {
  compare_with_torch<double>(1e-10, 1e-12);
}

TEST_CASE("the float LSTM model matches PyTorch within 1e-4 |b| + 1e-6", "[models][torch]") {
  compare_with_torch<float>(1e-4, 1e-6);
}
