// End to end: train.loss = von_mises through the real CLI on the pool-small logs. The model also
// outputs a concentration; eval reports the coverage of its 68 % and 95 % intervals and the
// predictions (eval's CSV and predict's lines) carry its mean resultant length as `confidence`
// and the 68 % half-width as `interval_68_deg` (docs/metrics.md); a paper (mse) model's reports
// have no coverage keys.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "json_schema.hpp"
#include "pool_small.hpp"
#include "run_command.hpp"
#include "run_ok.hpp"
#include "temp_dir.hpp"
#include "wavedir/io/safetensors.hpp"

using Json = nlohmann::json;
using wavedir::test::file_exists;
using wavedir::test::read_text;
using wavedir::test::run_ok;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The cells of one column of a predictions CSV, as numbers.
std::vector<double> number_column(const std::string& csv, const std::string& name) {
  std::stringstream ss(csv);
  std::string line;
  std::getline(ss, line);
  const auto header = split(line);
  std::size_t col = header.size();
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) col = i;
  REQUIRE(col < header.size());
  std::vector<double> out;
  while (std::getline(ss, line)) out.push_back(std::stod(split(line).at(col)));
  return out;
}

}  // namespace

TEST_CASE("a von_mises model reports interval coverage and a confidence per prediction", "[e2e][loss]") {
  TempDir dir;
  const std::string inputs = wavedir::test::pool_small_segments(dir);
  const std::string win = dir.file("win");
  run_ok("window --config " + source_path("configs/window/body-trajectory.json") + inputs + " --out " + win);
  const std::string model = dir.file("vm.safetensors");
  const std::string small = " --set train.model.hidden=4 --set train.epochs=2 --set train.batch_size=64";
  const Json train = run_ok("train --set train.loss=von_mises" + small + " --data " + win + " --out " + model);
  CHECK(train["config"]["train"]["loss"] == "von_mises");
  const auto file = wavedir::io::SafetensorsFile::load(model);
  CHECK(Json::parse(file.metadata.at("model"))["loss"] == "von_mises");
  CHECK(file.metadata.at("format_version") == "2");

  const Json eval = run_ok("eval --model " + model + " --data " + win + "/test.safetensors --predictions " +
                           dir.file("p.csv") + " --report " + dir.file("e.json"));
  for (const char* key : {"coverage_68_pct", "coverage_95_pct"}) {
    INFO(key);
    REQUIRE(eval["metrics"][key].is_number());
    CHECK(eval["metrics"][key].get<double>() >= 0.0);
    CHECK(eval["metrics"][key].get<double>() <= 100.0);
  }
  CHECK(eval["metrics"]["coverage_68_pct"].get<double>() <= eval["metrics"]["coverage_95_pct"].get<double>());
  // The training-free rows state no concentration.
  REQUIRE(eval["results"]["baselines"].contains("constant"));
  CHECK(eval["results"]["baselines"]["constant"].dump().find("coverage_68_pct") == std::string::npos);
  // confidence = A(kappa) in (0, 1); interval_68_deg = the 68 % half-width in (0, 180) deg, and
  // the one falls as the other rises (both are monotone in kappa).
  const auto conf = number_column(read_text(dir.file("p.csv")), "confidence");
  const auto width = number_column(read_text(dir.file("p.csv")), "interval_68_deg");
  REQUIRE(!conf.empty());
  REQUIRE(conf.size() == width.size());
  for (std::size_t i = 0; i < conf.size(); ++i) {
    CHECK((conf[i] > 0.0 && conf[i] < 1.0));
    CHECK((width[i] > 0.0 && width[i] < 180.0));
    if (i > 0 && conf[i] > conf[i - 1]) CHECK(width[i] <= width[i - 1]);
  }

  // predict streams the same column from a raw log.
  const std::string log = source_path("datasets/pool-small/traj_02.csv");
  const auto r = run_wavedir("predict --model " + model + " --input " + log + " --out " + dir.file("s.csv"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto streamed = number_column(read_text(dir.file("s.csv")), "confidence");
  const auto streamed_width = number_column(read_text(dir.file("s.csv")), "interval_68_deg");
  REQUIRE(!streamed.empty());
  for (double c : streamed) CHECK((c > 0.0 && c < 1.0));
  for (double w : streamed_width) CHECK((w > 0.0 && w < 180.0));

  // The paper's loss: no coverage keys at all, the confidence is the output's norm as before.
  const std::string paper = dir.file("mse.safetensors");
  run_ok("train" + small + " --data " + win + " --out " + paper);
  const Json plain = run_ok("eval --model " + paper + " --data " + win + "/test.safetensors --report " + dir.file("e2.json"));
  CHECK_FALSE(plain["metrics"].contains("coverage_68_pct"));
  CHECK_FALSE(plain["metrics"].contains("coverage_95_pct"));
}

TEST_CASE("kappa_calibration scales the concentrations eval and predict use, in a format_version 3 checkpoint",
          "[e2e][loss]") {
  TempDir dir;
  const std::string inputs = wavedir::test::pool_small_segments(dir);
  const std::string win = dir.file("win");
  run_ok("window --config " + source_path("configs/window/body-trajectory.json") + inputs + " --out " + win);
  // Both hold out the same whole logs (the same seed), so they are the same model; one scales.
  const std::string small = " --set train.loss=von_mises --set train.model.hidden=4 --set train.epochs=2"
                            " --set train.batch_size=64 --set train.val_fraction=0.3 --set train.val_split=trajectories";
  const std::string plain = dir.file("plain.safetensors"), calibrated = dir.file("cal.safetensors");
  run_ok("train" + small + " --data " + win + " --out " + plain);
  const Json train = run_ok("train" + small + " --set train.kappa_calibration=validation --data " + win + " --out " +
                            calibrated + " --report " + dir.file("t.json"));
  CHECK(wavedir::test::validate_report(train).empty());  // docs/schemas/train.schema.json's kappa_calibration
  const Json& k = train["results"]["kappa_calibration"];
  REQUIRE(k["scale"].is_number());
  const double scale = k["scale"].get<double>();
  CHECK(scale > 0.0);
  CHECK(k["validation_windows"] == train["results"]["val_windows"]);
  CHECK(k["validation_coverage_68_pct"]["before"].is_number());
  const auto file = wavedir::io::SafetensorsFile::load(calibrated);
  CHECK(file.metadata.at("format_version") == "3");
  CHECK(std::stod(file.metadata.at("kappa_scale")) == Approx(scale));
  CHECK(wavedir::io::SafetensorsFile::load(plain).metadata.at("format_version") == "2");

  // eval: the same means, the intervals of scale x kappa (wider when the scale is below 1).
  const auto widths = [&](const std::string& model, const std::string& name) {
    run_ok("eval --model " + model + " --data " + win + "/test.safetensors --predictions " + dir.file(name) +
           " --report " + dir.file(name + ".json"));
    return number_column(read_text(dir.file(name)), "interval_68_deg");
  };
  const auto w0 = widths(plain, "p0.csv"), w1 = widths(calibrated, "p1.csv");
  REQUIRE(w0.size() == w1.size());
  REQUIRE(!w0.empty());
  CHECK(number_column(read_text(dir.file("p0.csv")), "rel_pred_deg") ==
        number_column(read_text(dir.file("p1.csv")), "rel_pred_deg"));
  for (std::size_t i = 0; i < w0.size(); ++i) CHECK((scale < 1.0 ? w1[i] > w0[i] : w1[i] < w0[i]));

  // predict streams with the same scale.
  const std::string log = source_path("datasets/pool-small/traj_02.csv");
  for (const auto& [model, out] : {std::pair{plain, "s0.csv"}, std::pair{calibrated, "s1.csv"}}) {
    const auto r = run_wavedir("predict --model " + model + " --input " + log + " --out " + dir.file(out));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  const auto s0 = number_column(read_text(dir.file("s0.csv")), "interval_68_deg");
  const auto s1 = number_column(read_text(dir.file("s1.csv")), "interval_68_deg");
  REQUIRE(s0.size() == s1.size());
  REQUIRE(!s0.empty());
  for (std::size_t i = 0; i < s0.size(); ++i) CHECK((scale < 1.0 ? s1[i] > s0[i] : s1[i] < s0[i]));
}

TEST_CASE("an unknown loss is a usage error naming the key, with a suggestion, and writes nothing", "[e2e][loss][bad-input]") {
  TempDir dir;
  dir.write("win/train.safetensors", "");  // never read: the config is refused first
  const auto r = run_wavedir("train --set train.loss=vonmises --data " + dir.file("win") + " --out " + dir.file("m.safetensors"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/train/loss") != std::string::npos);
  CHECK(r.err.find("did you mean \"von_mises\"?") != std::string::npos);
  CHECK_FALSE(file_exists(dir.file("m.safetensors")));
}

// Ensembles (docs/metrics.md "Ensembles"): two von Mises models of one pipeline (seeds 0 and 1)
// given as --model twice. eval reports each member's row beside the ensemble's, those rows
// equal to the members' own evals; eval --causal and predict combine the same way row by row;
// the ensemble's direction is the concentration-weighted mean of the members' (checked on
// predict's lines); a member of another pipeline is refused naming it.
TEST_CASE("an ensemble of two models: members' rows, the combination in eval, eval --causal and predict", "[e2e][loss][ensemble]") {
  TempDir dir;
  const std::string inputs = wavedir::test::pool_small_segments(dir);
  const std::string win = dir.file("win");
  run_ok("window --config " + source_path("configs/window/body-trajectory.json") + inputs + " --out " + win);
  const std::string small = " --set train.loss=von_mises --set train.model.hidden=4 --set train.epochs=2 --set train.batch_size=64";
  const std::string a = dir.file("a.safetensors"), b = dir.file("b.safetensors");
  run_ok("train" + small + " --set train.seed=0 --data " + win + " --out " + a);
  run_ok("train" + small + " --set train.seed=1 --data " + win + " --out " + b);
  const std::string test = " --data " + win + "/test.safetensors";
  const Json ea = run_ok("eval --model " + a + test + " --report " + dir.file("ea.json"));
  const Json eb = run_ok("eval --model " + b + test + " --report " + dir.file("eb.json"));
  const Json ens = run_ok("eval --model " + a + " --model " + b + test + " --report " + dir.file("e.json"));
  CHECK(wavedir::test::validate_report(ens).empty());  // docs/schemas/eval.schema.json's results.ensemble
  const auto& members = ens["results"]["ensemble"]["members"];
  REQUIRE(members.size() == 2);
  CHECK(members[0]["model"] == a);
  CHECK(members[0]["metrics"]["angular_score_deg"] == ea["metrics"]["angular_score_deg"]);
  CHECK(members[1]["metrics"]["angular_score_deg"] == eb["metrics"]["angular_score_deg"]);
  CHECK(ens["metrics"]["angular_score_deg"] != ea["metrics"]["angular_score_deg"]);
  CHECK(ens["inputs"].size() == 3);  // both checkpoints and the windows

  // The stream: predict's lines are eval --causal's, and each is the members' combination.
  const std::string log = inputs.substr(inputs.rfind(' ') + 1);
  run_ok("eval --causal --model " + a + " --model " + b + " --data " + log + " --predictions " + dir.file("c.csv") +
         " --report " + dir.file("c.json"));
  for (const auto& [model, name] : {std::pair<std::string, std::string>{" --model " + a, "pa.csv"}, {" --model " + b, "pb.csv"},
                                    {" --model " + a + " --model " + b, "p.csv"}}) {
    const auto r = run_wavedir("predict" + model + " --input " + log + " --out " + dir.file(name));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  const auto pred = number_column(read_text(dir.file("p.csv")), "wave_dir_pred_deg");
  const auto causal = number_column(read_text(dir.file("c.csv")), "wave_dir_pred_deg");
  const auto da = number_column(read_text(dir.file("pa.csv")), "wave_dir_pred_deg");
  const auto db = number_column(read_text(dir.file("pb.csv")), "wave_dir_pred_deg");
  const auto ka = number_column(read_text(dir.file("pa.csv")), "confidence");
  REQUIRE(pred.size() == da.size());
  REQUIRE(pred.size() == db.size());
  REQUIRE(!pred.empty());
  CHECK(causal.size() <= pred.size());  // eval --causal scores the steady rows only
  // Each ensemble direction lies on the shorter arc between its members' (a weighted mean).
  for (std::size_t i = 0; i < pred.size(); ++i) {
    const auto arc = [](double x, double y) { return std::abs(std::remainder(x - y, 360.0)); };
    INFO("row " << i << ": " << da[i] << ", " << db[i] << " -> " << pred[i]);
    CHECK(arc(pred[i], da[i]) + arc(pred[i], db[i]) == Approx(arc(da[i], db[i])).margin(1e-6));
  }
  CHECK(ka.size() == da.size());

  // eval.ensemble.*: the ensemble's concentration scaled and its outlier share set, the
  // directions untouched; recorded in results.ensemble.calibration; narrower intervals in predict.
  const std::string calibrated = " --set eval.ensemble.kappa_scale=4 --set eval.ensemble.outlier=0.01";
  const Json cal = run_ok("eval --model " + a + " --model " + b + test + calibrated + " --report " + dir.file("cal.json"));
  CHECK(wavedir::test::validate_report(cal).empty());
  CHECK(cal["results"]["ensemble"]["calibration"]["kappa_scale"].get<double>() == 4.0);
  CHECK(cal["results"]["ensemble"]["calibration"]["outlier"].get<double>() == 0.01);
  CHECK(cal["metrics"]["angular_score_deg"] == ens["metrics"]["angular_score_deg"]);
  CHECK(cal["metrics"]["coverage_68_pct"].get<double>() <= ens["metrics"]["coverage_68_pct"].get<double>());
  CHECK_FALSE(ens["results"]["ensemble"].contains("calibration"));
  const auto pc = run_wavedir("predict --model " + a + " --model " + b + calibrated + " --input " + log + " --out " + dir.file("pc.csv"));
  REQUIRE(pc.exit_code == 0);
  const auto narrow = number_column(read_text(dir.file("pc.csv")), "interval_68_deg");
  const auto wide = number_column(read_text(dir.file("p.csv")), "interval_68_deg");
  REQUIRE(narrow.size() == wide.size());
  REQUIRE(!narrow.empty());
  for (std::size_t i = 0; i < narrow.size(); ++i) CHECK(narrow[i] < wide[i]);
  CHECK(number_column(read_text(dir.file("pc.csv")), "wave_dir_pred_deg") == pred);
  // One model is no ensemble: the key is refused by name, nothing written.
  const auto one = run_wavedir("eval --model " + a + test + calibrated + " --report " + dir.file("one.json"));
  CHECK(one.exit_code == 2);
  CHECK_THAT(one.err, Catch::Contains("/eval/ensemble/kappa_scale") && Catch::Contains("more than once"));
  CHECK_FALSE(file_exists(dir.file("one.json")));

  // A member whose windows are another n: refused by name, nothing written.
  const std::string win12 = dir.file("win12");
  run_ok("window --config " + source_path("configs/window/body-trajectory.json") + " --set window.n=12" + inputs + " --out " + win12);
  const std::string c = dir.file("c.safetensors");
  run_ok("train" + small + " --data " + win12 + " --out " + c);
  const auto r = run_wavedir("eval --model " + a + " --model " + c + test + " --report " + dir.file("bad.json"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(c) && Catch::Contains("differs from") && Catch::Contains("in n"));
  CHECK_FALSE(file_exists(dir.file("bad.json")));
}
