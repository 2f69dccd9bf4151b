// The model registry: every entry builds its type, make_model() applies the entry's defaults and
// ranges, and the train section's flat model.* declarations follow the shared-name rule of
// models/registry.hpp.
#include <catch2/catch.hpp>

#include "wavedir/core/error.hpp"
#include "wavedir/models/registry.hpp"

using namespace wavedir;
using namespace wavedir::models;

namespace {

const params::Param& declaration(const std::vector<params::Param>& ps, const std::string& name) {
  for (const auto& p : ps)
    if (p.name == name) return p;
  FAIL("no declaration " << name);
  throw;
}

}  // namespace

TEST_CASE("every registry entry builds its type at its defaults", "[models][registry]") {
  REQUIRE(model_registry().front()->name == "lstm");  // the train section's default type
  CHECK(model_types().size() == model_registry().size());
  for (const auto* type : model_registry()) {
    INFO(type->name);
    CHECK(!type->label.empty());
    CHECK(!type->torch_class.empty());
    auto m = make_model<double>({{"type", type->name}, {"features", 3}, {"steps", 4}});
    CHECK(m->type() == type->name);
    for (const auto& p : type->hyperparameters) {
      INFO(p.name);
      // A key that is off unless given (mlp's input, bands_hz) stays out of the config while null.
      if (p.omit_when_null) CHECK_FALSE(m->config().contains(p.name));
      else CHECK(m->config().at(p.name) == p.default_value);
    }
    for (const auto& shared : type->shared_from_lstm) CHECK(find_hyperparameter(*model_registry().front(), shared));
  }
  CHECK_THROWS_WITH(find_model_type("gru"), Catch::Contains("'gru' is unknown"));
}

TEST_CASE("make_model validates against the type's own declarations and ignores other types' keys", "[models][registry]") {
  nlohmann::json c = {{"type", "mlstm"}, {"features", 3}, {"steps", 4}, {"hidden", 5000}};
  CHECK_THROWS_WITH(make_model<float>(c), Catch::Contains("hidden") && Catch::Contains("above the maximum 4096"));
  c["hidden"] = 3;
  c["units"] = "not mlstm's";  // train.model carries every type's keys
  CHECK(make_model<float>(c)->config().at("hidden") == 3);
  CHECK_THROWS_WITH(make_model<float>({{"type", "mlp"}, {"features", 3}, {"steps", 4}, {"units", {4, 0}}}),
                    Catch::Contains("units") && Catch::Contains("integers from 1 to 65536"));
}

TEST_CASE("hyperparameter errors name the key: huge layer widths, an even kernel, heads that do not divide d_model",
          "[models][registry][bad-input]") {
  // 1e12 units would be an allocation failure, not a message naming the key.
  CHECK_THROWS_WITH(make_model<float>({{"type", "mlp"}, {"features", 3}, {"steps", 4}, {"units", {1000000000000LL}}}),
                    Catch::Contains("mlp /model/units: must be a non-empty list of at most 32 integers from 1 to 65536"));
  CHECK_THROWS_WITH(make_model<float>({{"type", "cnn"}, {"features", 3}, {"steps", 4}, {"channels", {70000}}}),
                    Catch::Contains("/model/channels"));
  CHECK_THROWS_WITH(make_model<float>({{"type", "cnn"}, {"features", 3}, {"steps", 4}, {"kernel", 4}}),
                    Catch::Contains("cnn /model/kernel: must be odd"));
  CHECK_THROWS_WITH(make_model<float>({{"type", "transformer"}, {"features", 3}, {"steps", 4}, {"d_model", 30}, {"heads", 4}}),
                    Catch::Contains("model.d_model = 30 is not a multiple of model.heads = 4"));
}

TEST_CASE("the train section declares each hyperparameter name once, listing its types", "[models][registry]") {
  const auto ps = train_model_params();
  CHECK(ps.front().name == "model.type");
  CHECK(ps.front().choices == model_types());
  // Shared with the default type and agreeing: the LSTM's default, so {} resolves to the paper's LSTM.
  CHECK(declaration(ps, "model.hidden").default_value == 20);
  CHECK(declaration(ps, "model.hidden").help == "lstm, mlstm: hidden units per recurrent layer");
  CHECK(declaration(ps, "model.layers").default_value == 1);
  CHECK_THAT(declaration(ps, "model.layers").help, Catch::Contains("transformer: encoder layers"));
  // Not the default type's: no section default; make_model applies the type's own.
  CHECK(declaration(ps, "model.units").default_value.is_null());
  CHECK_THAT(declaration(ps, "model.units").help, Catch::EndsWith("(default [64,64])"));
  std::size_t names = 0;
  for (const auto& p : ps) names += p.name == "model.layers";
  CHECK(names == 1);
}

TEST_CASE("every model type's head follows the loss: 3 outputs for von_mises, refused for an unknown loss",
          "[models][registry][loss]") {
  for (const auto* type : model_registry()) {
    INFO(type->name);
    nlohmann::json c = {{"type", type->name}, {"features", 3}, {"steps", 4}, {"loss", "von_mises"}};
    if (type->name == "resnet18") c["width"] = 0.0625;
    auto m = make_model<float>(c, 2);
    CHECK(m->loss() == nn::Loss::VonMises);
    CHECK(m->outputs() == 3);
    CHECK(m->config().at("loss") == "von_mises");
    const auto& w = m->parameter("head.weight");
    CHECK(w.shape.size() == 2);
    CHECK(w.shape[0] == 3);
    CHECK(m->parameter("head.bias").shape == std::vector<std::int64_t>{3});
    // Batched and single-window outputs agree on all three values.
    std::vector<float> x(std::size_t(2 * 4 * 3));
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = float(std::sin(0.7 * double(i)));
    m->set_training(false);
    const float* out = m->forward(x.data(), 2);
    const std::vector<float> batched(out, out + 6);
    float one[3];
    m->forward_single(x.data() + 12, one);
    for (int k = 0; k < 3; ++k) CHECK(one[k] == Approx(batched[std::size_t(3 + k)]).margin(1e-5));
    // The paper's loss keeps its config as it always was: no "loss" key.
    c.erase("loss");
    auto paper = make_model<float>(c, 2);
    CHECK(paper->outputs() == 2);
    CHECK_FALSE(paper->config().contains("loss"));
  }
  CHECK_THROWS_WITH(make_model<float>({{"type", "lstm"}, {"features", 3}, {"steps", 4}, {"loss", "cauchy"}}),
                    Catch::Contains("loss \"cauchy\" is not one this build knows (mse, von_mises)"));
}
