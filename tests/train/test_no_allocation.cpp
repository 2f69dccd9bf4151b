// No heap allocation inside the training loop (docs/design.md §9): global operator new is replaced
// by a counting one, and on glibc malloc too (Eigen allocates its temporaries with malloc, not
// new), and several training steps, a partial batch and one-window predictions must count zero.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sanitizers.hpp"
#include "stream_fixture.hpp"
#include "synthetic.hpp"
#include "wavedir/train/predict.hpp"
#include "wavedir/train/predictor.hpp"
#include "wavedir/train/trainer.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> new_calls{0}, malloc_calls{0};
}  // namespace

// The replacements allocate with malloc and release with free, consistently for every form.
void* operator new(std::size_t n) {
  if (counting) ++new_calls;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (counting) ++new_calls;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
// GCC flags free() inside a replacement operator delete as mismatched, not knowing that the
// replacement operator new above allocates with malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

#if defined(__GLIBC__) && !defined(WAVEDIR_TEST_UNDER_ASAN)
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n) {
  if (counting) ++malloc_calls;
  return __libc_malloc(n);
}
#define WAVEDIR_COUNTS_MALLOC 1
#endif

using namespace wavedir;

namespace {

void expect_no_allocation(const nlohmann::json& model, std::int64_t steps, std::int64_t features) {
  train::TrainConfig cfg;
  cfg.model = model;
  cfg.batch_size = 32;
  cfg.clip_grad_norm = 1.0;  // exercise the clipping path too
  auto m = models::make_model<float>(train::model_config(cfg, features, steps), 1);
  train::Trainer trainer(*m, cfg);
  Rng rng(2);
  std::vector<float> x(std::size_t(32 * steps * features)), y(64);
  for (auto& v : x) v = float(rng.normal());
  for (auto& v : y) v = float(rng.uniform(-1, 1));
  float out[2];
  trainer.step(x.data(), y.data(), 32);  // warm-up outside the count

  new_calls = 0;
  malloc_calls = 0;
  counting = true;
  for (int s = 0; s < 5; ++s) trainer.step(x.data(), y.data(), 32);
  trainer.step(x.data(), y.data(), 7);  // the last, partial batch of an epoch
  train::predict_one(*m, x.data(), out);
  counting = false;
  INFO("model " << model.dump());
  CHECK(new_calls == 0);
  CHECK(malloc_calls == 0);
}

}  // namespace

TEST_CASE("training steps and one-window predictions do not allocate", "[train][alloc]") {
#ifdef WAVEDIR_COUNTS_MALLOC
  // The counter works: a vector allocates.
  counting = true;
  { std::vector<int> v(10); }
  counting = false;
  REQUIRE(new_calls > 0);
  REQUIRE(malloc_calls > 0);
#endif
  expect_no_allocation({{"type", "lstm"}, {"hidden", 20}, {"layers", 1}}, 9, 26);  // the paper's
  expect_no_allocation({{"type", "lstm"}, {"hidden", 10}, {"layers", 5}}, 29, 26);
  expect_no_allocation({{"type", "lstm"}, {"hidden", 100}, {"layers", 2}}, 29, 26);
  // Every other model type at its defaults on the paper's windows, and larger shapes whose
  // products exceed Eigen's stack panels.
  expect_no_allocation({{"type", "mlstm"}, {"hidden", 20}, {"layers", 1}}, 9, 26);
  expect_no_allocation({{"type", "mlstm"}, {"hidden", 100}, {"layers", 2}}, 29, 26);
  expect_no_allocation({{"type", "mlp"}}, 9, 26);
  expect_no_allocation({{"type", "mlp"}, {"units", {512, 256}}}, 29, 26);
  expect_no_allocation({{"type", "cnn"}}, 9, 26);
  expect_no_allocation({{"type", "cnn"}, {"channels", {128, 256}}, {"kernel", 5}}, 29, 26);
  expect_no_allocation({{"type", "transformer"}}, 9, 26);
  expect_no_allocation({{"type", "transformer"}, {"d_model", 128}, {"heads", 8}, {"ff", 512}, {"layers", 2}}, 29, 26);
  expect_no_allocation({{"type", "resnet18"}, {"width", 0.25}}, 9, 26);
  expect_no_allocation({{"type", "resnet18"}}, 9, 26);  // width 1.0: 512 x 1536 convolution products
  // The MLP on spectral input: its fixed stage (Welch segment, FFT, band moments) included.
  expect_no_allocation({{"type", "mlp"},
                        {"input", "spectral"},
                        {"bands_hz", {0.1, 0.2, 0.4}},
                        {"window",
                         {{"names", {"speed", "heave_motion", "pitch_sine", "roll_sine"}},
                          {"mean", {0.0, 0.0, 0.0, 0.0}},
                          {"std", {1.0, 1.0, 1.0, 1.0}},
                          {"rate_hz", 5.0}}}},
                       150, 4);
}

TEST_CASE("streaming prediction does not allocate once its rings are warm: memory does not grow", "[train][alloc][predict]") {
  for (const auto& model : {nlohmann::json{{"type", "lstm"}}, nlohmann::json{{"type", "mlp"}}}) {
    INFO("model " << model.dump());
    train::Predictor p(test::stream_checkpoint(model, 10), test::stream_log_columns(), "test");
    // Warm: past the spike, stationary, speed and 16 s smoothing windows.
    int i = 0;
    for (; i < 400; ++i) p.push(test::stream_log_row(i / test::kStreamRateHz, 0.4, 1.0).data());
    std::vector<std::vector<double>> rows;
    for (int k = 0; k < 5000; ++k) rows.push_back(test::stream_log_row((i + k) / test::kStreamRateHz, 0.4, 1.0));
    new_calls = 0;
    malloc_calls = 0;
    int estimates = 0;
    counting = true;
    for (const auto& r : rows) estimates += p.push(r.data()) != nullptr;
    counting = false;
    INFO("resets " << p.resets() << ", dropped " << nlohmann::json(p.dropped()).dump());
    CHECK(estimates == 5000);
    CHECK(new_calls == 0);
    CHECK(malloc_calls == 0);
  }
}

TEST_CASE("streaming prediction of a resampled model does not allocate once warm either", "[train][alloc][predict]") {
  // 10 Hz rows resampled to 2.5 Hz: one window row, and one estimate, per 4 rows.
  train::Predictor p(test::resampled_stream_checkpoint({{"type", "lstm"}}, 10, 2.5), test::stream_log_columns(), "test");
  int i = 0;
  for (; i < 400; ++i) p.push(test::stream_log_row(i / test::kStreamRateHz, 0.4, 1.0).data());
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < 4000; ++k) rows.push_back(test::stream_log_row((i + k) / test::kStreamRateHz, 0.4, 1.0));
  new_calls = 0;
  malloc_calls = 0;
  std::size_t estimates = 0;
  counting = true;
  for (const auto& r : rows) {
    p.push(r.data());
    estimates += p.estimates();
  }
  counting = false;
  CHECK(p.resets() == 0);
  CHECK(estimates >= 999);
  CHECK(estimates <= 1001);
  CHECK(new_calls == 0);
  CHECK(malloc_calls == 0);
}
