// ResNet-18 1-D: parameter and buffer tables (PyTorch's keys), the committed float64 PyTorch
// fixture in both batch norm modes (outputs, loss, gradients, running statistics, Adam steps),
// whole-model gradients against central differences in both modes, the mode switch, checkpoints.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "../nn/gradcheck.hpp"
#include "adam_drift.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/models/resnet18_model.hpp"
#include "wavedir/nn/loss.hpp"

using namespace wavedir;
using namespace wavedir::models;

namespace {

nlohmann::json load_fixture() {
  std::ifstream f(std::string(WAVEDIR_SOURCE_DIR) + "/tests/fixtures/torch_resnet18.json");
  REQUIRE(f.good());
  return nlohmann::json::parse(f);
}

template <typename T>
void check_close(const T* got, const nlohmann::json& expected, double rel, double abs, const std::string& what) {
  INFO(what);
  REQUIRE(expected.is_array());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const double b = expected[i], a = double(got[i]);
    if (!(std::abs(a - b) <= rel * std::abs(b) + abs)) {
      INFO("index " << i << ": wavedir " << a << ", torch " << b << ", diff " << (a - b));
      CHECK(false);
      return;
    }
  }
  CHECK(true);
}

template <typename T>
void check_buffers(const Model<T>& m, const nlohmann::json& expected, double rel, double abs, const std::string& what) {
  REQUIRE(expected.size() == m.buffer_table().size());
  for (const auto& e : m.buffer_table()) {
    INFO(what << " " << e.name);
    REQUIRE(expected.contains(e.name));
    const nlohmann::json& ex = expected.at(e.name);
    if (e.int64) CHECK(m.counters()[e.offset] == ex.template get<std::int64_t>());
    else check_close(m.buffers() + e.offset, expected.at(e.name), rel, abs, what + " " + e.name);
  }
}

// The fixture's parameters and buffers into a fresh model.
template <typename T>
std::unique_ptr<Model<T>> fixture_model(const nlohmann::json& fx) {
  auto m = make_model<T>(fx.at("config"));
  const auto& table = m->parameter_table();
  REQUIRE(table.size() == fx.at("params").size());
  for (const auto& e : table) {
    INFO(e.name);
    REQUIRE(fx.at("params").contains(e.name));
    const auto& p = fx.at("params").at(e.name);
    const std::vector<std::int64_t> shape = p.at("shape");
    REQUIRE(shape == e.shape);
    const std::vector<double> data = p.at("data");
    for (Index i = 0; i < e.size; ++i) m->params()[e.offset + i] = T(data[std::size_t(i)]);
  }
  REQUIRE(m->buffer_table().size() == fx.at("buffers").size());
  for (const auto& e : m->buffer_table()) {
    INFO(e.name);
    REQUIRE(fx.at("buffers").contains(e.name));
    const auto& b = fx.at("buffers").at(e.name);
    const std::vector<std::int64_t> bshape = b.at("shape");
    REQUIRE(bshape == e.shape);
    CHECK(b.at("dtype") == (e.int64 ? "I64" : "F64"));
    const std::vector<double> data = b.at("data");
    for (Index i = 0; i < e.size; ++i) {
      if (e.int64) m->counters()[e.offset + i] = std::int64_t(data[std::size_t(i)]);
      else m->buffers()[e.offset + i] = T(data[std::size_t(i)]);
    }
  }
  return m;
}

template <typename T>
void check_against_torch(double rel, double abs) {
  const auto fx = load_fixture();
  const Index B = fx.at("batch").get<Index>();
  std::vector<T> x, y;
  for (double v : fx.at("x").get<std::vector<double>>()) x.push_back(T(v));
  for (double v : fx.at("y").get<std::vector<double>>()) y.push_back(T(v));
  std::vector<T> dout(std::size_t(2 * B));
  for (const bool training : {true, false}) {
    const std::string mode = training ? "train" : "eval";
    INFO("batch norm mode " << mode);
    auto m = fixture_model<T>(fx);
    REQUIRE(Index(x.size()) == B * m->steps() * m->features());
    m->set_training(training);
    const auto& ex = fx.at(mode);
    const T* out = m->forward(x.data(), B);
    check_close(out, ex.at("output"), rel, abs, mode + " output");
    const double loss = nn::mse_forward(out, y.data(), 2 * B), expected_loss = ex.at("loss");
    CHECK(std::abs(loss - expected_loss) <= rel * std::abs(expected_loss) + abs);
    nn::mse_backward(dout.data(), out, y.data(), 2 * B);
    m->zero_grad();
    m->backward(dout.data());
    for (const auto& e : m->parameter_table())
      check_close(m->grads() + e.offset, ex.at("grads").at(e.name), rel, abs, mode + " grad " + e.name);
    if (training) check_buffers(*m, ex.at("buffers"), rel, abs, "buffers after one training forward");
  }
  // PyTorch's Adam (as test_baselines_fixture.cpp) in training mode from the given state.
  auto m = fixture_model<T>(fx);
  const auto& cfg = fx.at("adam");
  const double lr = cfg.at("lr"), b1 = cfg.at("betas")[0], b2 = cfg.at("betas")[1], eps = cfg.at("eps");
  std::vector<double> mom(std::size_t(m->num_params()), 0.0), var(mom.size(), 0.0);
  test::AdamDriftBound drift(mom.size(), lr, b1, b2, eps, rel, abs);
  const int steps = cfg.at("steps");
  for (int t = 1; t <= steps; ++t) {
    m->zero_grad();
    nn::mse_backward(dout.data(), m->forward(x.data(), B), y.data(), 2 * B);
    m->backward(dout.data());
    drift.step(m->grads());
    const double c1 = 1 - std::pow(b1, t), c2 = std::sqrt(1 - std::pow(b2, t));
    for (Index i = 0; i < m->num_params(); ++i) {
      const double g = double(m->grads()[i]);
      mom[std::size_t(i)] = b1 * mom[std::size_t(i)] + (1 - b1) * g;
      var[std::size_t(i)] = b2 * var[std::size_t(i)] + (1 - b2) * g * g;
      m->params()[i] = T(double(m->params()[i]) - (lr / c1) * mom[std::size_t(i)] / (std::sqrt(var[std::size_t(i)]) / c2 + eps));
    }
  }
  // Each parameter within its own tolerance plus how far Adam can carry the gradients' (adam_drift.hpp).
  for (const auto& e : m->parameter_table()) {
    INFO("after Adam " << e.name);
    const std::vector<double> expected = cfg.at("params").at(e.name);
    REQUIRE(Index(expected.size()) == e.size);
    std::string miss;
    for (Index i = 0; i < e.size && miss.empty(); ++i) {
      const double got = double(m->params()[e.offset + i]), b = expected[std::size_t(i)];
      const double tol = rel * std::abs(b) + abs + drift[std::size_t(e.offset + i)];
      if (!(std::abs(got - b) <= tol))
        miss = "index " + std::to_string(i) + ": wavedir " + std::to_string(got) + ", torch " + std::to_string(b) + ", tolerance " + std::to_string(tol);
    }
    INFO(miss);
    CHECK(miss.empty());
  }
  check_buffers(*m, cfg.at("buffers"), rel, abs, "buffers after the Adam steps");
  m->set_training(false);
  check_close(m->forward(x.data(), B), cfg.at("eval_output"), rel, abs, "eval output after the Adam steps");
}

// Width 1/32 (channels 2, 4, 8, 16) on 9 steps of 4 features, 8 windows: batch statistics over
// at least 16 values per channel (fewer make the normalization ill-conditioned, and the
// difference quotient's truncation error then exceeds the tolerance).
std::unique_ptr<Model<double>> small_double_model(std::uint64_t seed) {
  return make_model<double>({{"type", "resnet18"}, {"features", 4}, {"steps", 9}, {"width", 0.03125}}, seed);
}

void check_model_gradients(bool training) {
  const Index B = 8;
  auto m = small_double_model(41);
  Rng rng(42);
  auto x = gradcheck::random_vector(std::size_t(B * 9 * 4), rng), y = gradcheck::random_vector(std::size_t(2 * B), rng);
  for (int i = 0; i < 3; ++i) m->forward(x.data(), B);  // running statistics away from 0 and 1
  for (Index i = 0; i < m->num_buffers(); ++i) m->buffers()[i] += 0.1 * std::sin(double(i));
  m->set_training(training);
  auto loss = [&] { return nn::mse_forward(m->forward(x.data(), B), y.data(), 2 * B); };
  std::vector<double> dout(std::size_t(2 * B));
  nn::mse_backward(dout.data(), m->forward(x.data(), B), y.data(), 2 * B);
  m->zero_grad();
  m->backward(dout.data());
  for (const auto& e : m->parameter_table()) {
    std::vector<double> analytic(m->grads() + e.offset, m->grads() + e.offset + e.size);
    gradcheck::check(e.name, m->params() + e.offset, std::size_t(e.size), analytic, loss);
  }
}

}  // namespace

TEST_CASE("the ResNet-18 tables use torchvision's state_dict keys with batch norm buffers", "[models][resnet18]") {
  Resnet18Model<float> m(26, 9, 1.0);
  const auto& t = m.parameter_table();
  // Stem 3, 8 blocks x 6, 3 projections x 3, head 2.
  REQUIRE(t.size() == 3 + 8 * 6 + 3 * 3 + 2);
  CHECK(t[0].name == "conv1.weight");
  CHECK(t[0].shape == std::vector<std::int64_t>{64, 26, 3});
  CHECK(m.parameter("layer1.0.conv2.weight").shape == std::vector<std::int64_t>{64, 64, 3});
  CHECK(m.parameter("layer2.0.conv1.weight").shape == std::vector<std::int64_t>{128, 64, 3});
  CHECK(m.parameter("layer2.0.downsample.0.weight").shape == std::vector<std::int64_t>{128, 64, 1});
  CHECK(m.parameter("layer4.1.bn2.bias").shape == std::vector<std::int64_t>{512});
  CHECK(m.parameter("head.weight").shape == std::vector<std::int64_t>{2, 512});
  CHECK_THROWS(m.parameter("layer1.0.downsample.0.weight"));  // same shape: identity shortcut
  CHECK_THROWS(m.parameter("conv1.bias"));                    // convolutions without bias
  // Buffers: 20 batch norms x (running_mean, running_var, num_batches_tracked).
  const auto& bt = m.buffer_table();
  REQUIRE(bt.size() == 60);
  CHECK(bt[0].name == "bn1.running_mean");
  CHECK(bt[1].name == "bn1.running_var");
  CHECK(bt[2].name == "bn1.num_batches_tracked");
  CHECK(bt[2].int64);
  CHECK(bt[2].shape.empty());
  CHECK(m.num_counters() == 20);
  CHECK(m.num_buffers() == 2 * (64 + 4 * 64 + 5 * 128 + 5 * 256 + 5 * 512));
  // PyTorch's count for ResNet18_1d(26): convs + BN affine + head.
  const Index convs = 64 * 26 * 3 + 4 * 64 * 64 * 3 + (128 * 64 * 3 + 3 * 128 * 128 * 3 + 128 * 64) +
                      (256 * 128 * 3 + 3 * 256 * 256 * 3 + 256 * 128) + (512 * 256 * 3 + 3 * 512 * 512 * 3 + 512 * 256);
  CHECK(m.num_params() == convs + m.num_buffers() + 2 * 512 + 2);
  CHECK(m.config() == nlohmann::json{{"type", "resnet18"}, {"features", 26}, {"steps", 9}, {"width", 1.0}});
  // The width factor: 0.25 -> 16, 32, 64, 128; rounding half up; at least one channel.
  CHECK(Resnet18Model<float>(26, 9, 0.25).parameter("head.weight").shape == std::vector<std::int64_t>{2, 128});
  CHECK(Resnet18Model<float>::scaled_channels(64, 0.0390625) == 3);  // 2.5 -> 3
  CHECK(Resnet18Model<float>::scaled_channels(64, 0.001) == 1);
}

TEST_CASE("ResNet-18 initialization is PyTorch's default and deterministic for a seed", "[models][resnet18]") {
  auto a = make_model<float>({{"type", "resnet18"}, {"features", 26}, {"steps", 9}, {"width", 0.25}}, 3);
  auto b = make_model<float>(a->config(), 3);
  for (Index i = 0; i < a->num_params(); ++i) REQUIRE(a->params()[i] == b->params()[i]);
  const auto& stem = a->parameter("conv1.weight");
  double max_abs = 0.0;
  for (Index i = 0; i < stem.size; ++i) max_abs = std::max(max_abs, std::abs(double(a->params()[stem.offset + i])));
  CHECK(max_abs <= 1.0 / std::sqrt(26.0 * 3));
  CHECK(max_abs > 0.9 / std::sqrt(26.0 * 3));
  const auto& g = a->parameter("layer3.1.bn1.weight");
  const auto& beta = a->parameter("layer3.1.bn1.bias");
  CHECK(a->params()[g.offset] == 1.0f);
  CHECK(a->params()[beta.offset] == 0.0f);
  for (const auto& e : a->buffer_table()) {
    INFO(e.name);
    if (e.int64) CHECK(a->counters()[e.offset] == 0);
    else CHECK(a->buffers()[e.offset] == (e.name.find("running_var") != std::string::npos ? 1.0f : 0.0f));
  }
  CHECK_THROWS_AS(make_model<float>({{"type", "resnet18"}, {"features", 26}, {"steps", 9}, {"width", 0}}), ConfigError);
  CHECK_THROWS_AS(make_model<float>({{"type", "resnet18"}, {"features", 26}, {"steps", 9}, {"width", "wide"}}),
                  ConfigError);
}

TEST_CASE("ResNet-18 matches its PyTorch twin in both batch norm modes", "[models][resnet18][torch]") {
  // The fixture's results hold 13 significant digits (to stay small): the double build agrees to that.
  check_against_torch<double>(1e-10, 1e-12);
  check_against_torch<float>(1e-4, 1e-6);
}

TEST_CASE("ResNet-18 gradients match central differences in training mode", "[models][resnet18]") {
  check_model_gradients(true);
}

TEST_CASE("ResNet-18 gradients match central differences in eval mode", "[models][resnet18]") {
  check_model_gradients(false);
}

TEST_CASE("ResNet-18 running statistics move in training mode only", "[models][resnet18]") {
  auto m = make_model<float>({{"type", "resnet18"}, {"features", 4}, {"steps", 7}, {"width", 0.125}}, 5);
  const Index B = 6, W = 7 * 4;
  Rng rng(6);
  std::vector<float> x(std::size_t(B * W));
  for (auto& v : x) v = float(2.0 + rng.normal());
  CHECK(m->training());
  m->forward(x.data(), B);
  m->forward(x.data(), B);
  for (Index i = 0; i < m->num_counters(); ++i) CHECK(m->counters()[i] == 2);
  const auto& rm = m->buffer_table()[0];  // bn1.running_mean: 0.19 of the batch mean after two steps
  CHECK(m->buffers()[rm.offset] != 0.0f);
  const std::vector<float> before(m->buffers(), m->buffers() + m->num_buffers());
  m->set_training(false);
  const float* out = m->forward(x.data(), B);
  const std::vector<float> batched(out, out + 2 * B);
  for (Index i = 0; i < m->num_buffers(); ++i) CHECK(m->buffers()[i] == before[std::size_t(i)]);
  for (Index i = 0; i < m->num_counters(); ++i) CHECK(m->counters()[i] == 2);
  // In eval mode a window's output does not depend on the batch around it.
  for (Index b = 0; b < B; ++b) {
    float one[2];
    m->forward_single(x.data() + b * W, one);
    CHECK(one[0] == Approx(batched[std::size_t(2 * b)]).margin(1e-5));
    CHECK(one[1] == Approx(batched[std::size_t(2 * b + 1)]).margin(1e-5));
  }
}

TEST_CASE("a ResNet-18 checkpoint keeps the running statistics and num_batches_tracked as int64", "[models][resnet18][checkpoint]") {
  test::TempDir dir;
  auto m = make_model<float>({{"type", "resnet18"}, {"features", 4}, {"steps", 6}, {"width", 0.0625}}, 8);
  Rng rng(9);
  std::vector<float> x(std::size_t(5 * 6 * 4));
  for (auto& v : x) v = float(rng.normal());
  for (int i = 0; i < 3; ++i) m->forward(x.data(), 5);
  const std::string path = dir.file("resnet.safetensors");
  save_checkpoint(*m, path);
  const auto file = io::SafetensorsFile::load(path);
  CHECK(file.tensors.size() == m->parameter_table().size() + m->buffer_table().size());
  CHECK(file.get("layer2.0.downsample.1.num_batches_tracked", io::DType::I64).shape.empty());
  CHECK(file.get_i64("bn1.num_batches_tracked") == std::vector<std::int64_t>{3});
  CHECK(file.get("layer4.1.bn2.running_var", io::DType::F32).shape == std::vector<std::int64_t>{32});
  Checkpoint ck = load_checkpoint(path);
  REQUIRE(ck.model->config() == m->config());
  for (Index i = 0; i < m->num_params(); ++i) REQUIRE(ck.model->params()[i] == m->params()[i]);
  for (Index i = 0; i < m->num_buffers(); ++i) REQUIRE(ck.model->buffers()[i] == m->buffers()[i]);
  for (Index i = 0; i < m->num_counters(); ++i) REQUIRE(ck.model->counters()[i] == 3);
  m->set_training(false);
  ck.model->set_training(false);
  const std::vector<float> a(m->forward(x.data(), 5), m->forward(x.data(), 5) + 10);
  const float* b = ck.model->forward(x.data(), 5);
  for (int i = 0; i < 10; ++i) CHECK(b[i] == a[std::size_t(i)]);
  // A missing buffer is an error, as PyTorch's strict load.
  auto f = checkpoint_file(*m);
  f.tensors.erase("layer1.1.bn1.running_mean");
  CHECK_THROWS_AS(checkpoint_from_file(f), DataError);
}
