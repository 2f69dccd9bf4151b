// libFuzzer target: the checkpoint loader (models::checkpoint_from_file on a parsed
// safetensors file, what load_checkpoint() does). A model it accepts must run one window.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "wavedir/models/checkpoint.hpp"

namespace {
// Larger accepted models are not run: one forward pass would take longer than an execution
// should (a model's size is bounded by its declared ranges, not by this target).
constexpr long long kMaxRunParams = 200000;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  return wavedir::fuzz::run_one([&] {
    const auto file = wavedir::io::SafetensorsFile::parse(bytes, "fuzz.safetensors");
    const auto checkpoint = wavedir::models::checkpoint_from_file(file);
    auto& model = *checkpoint.model;
    if (model.num_params() > kMaxRunParams) return;
    model.set_training(false);
    const std::vector<float> window(static_cast<std::size_t>(model.steps() * model.features()), 0.5f);
    float out[2];
    model.forward_single(window.data(), out);
  });
}
