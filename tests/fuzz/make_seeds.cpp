// Writes the binary and derived seeds of the fuzz corpora (scripts/fuzz.sh runs it before the
// targets; the text seeds are the repository's files themselves):
//   checkpoint/  one checkpoint per model type, at the sizes of its PyTorch fixture, with the
//                metadata `wavedir train` adds;
//   safetensors/ the same files and one tensor of every dtype, a scalar and an empty tensor;
//   csv/         the sbg fixture read through its format file and written as a canonical CSV.
// Usage: make_seeds SOURCE_DIR CORPUS_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/io/csv.hpp"
#include "wavedir/io/log_reader.hpp"
#include "wavedir/io/safetensors.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/models/registry.hpp"

namespace fs = std::filesystem;
using namespace wavedir;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

void checkpoints(const fs::path& source, const fs::path& corpus) {
  for (const auto& entry : fs::directory_iterator(source / "tests/fixtures")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("torch_", 0) != 0 || entry.path().extension() != ".json") continue;
    const auto config = nlohmann::json::parse(std::ifstream(entry.path())).at("config");
    auto model = models::make_model<float>(config, 1);
    const models::Metadata extra = {
        {"n", std::to_string(config.at("steps").get<int>())},
        {"rate_hz", "8"},
        {"standardization", R"({"mean": [0.0], "std": [1.0]})"},
        {"training_mean_rel_deg", "12.5"}};
    const std::string bytes = models::checkpoint_file(*model, extra).serialize();
    const std::string type = config.at("type").get<std::string>();
    write(corpus / "checkpoint" / (type + ".safetensors"), bytes);
    write(corpus / "safetensors" / (type + ".safetensors"), bytes);
  }
}

void dtypes(const fs::path& corpus) {
  io::SafetensorsFile file;
  file.metadata = {{"format", "test"}, {"note", "every dtype"}};
  const float f32[] = {1.5f, -2.0f};
  const double f64[] = {3.25};
  const std::int32_t i32[] = {7, -8, 9};
  const std::int64_t i64[] = {1LL << 40};
  const std::uint8_t u8[] = {0, 255};
  file.add_f32("f32", {2}, f32);
  file.add_f64("scalar_f64", {}, f64);
  file.add_i32("i32", {3, 1}, i32);
  file.add_i64("i64", {1}, i64);
  file.add("u8", io::DType::U8, {2}, u8);
  file.add("bool", io::DType::BOOL, {2}, u8);
  file.add_f32("empty", {0, 3}, nullptr);
  write(corpus / "safetensors" / "dtypes.safetensors", file.serialize());
}

void canonical_csv(const fs::path& source, const fs::path& corpus) {
  auto log = io::open_log((source / "tests/fixtures/sbg").string(), (source / "configs/formats/sbg-basic-logger.json").string());
  fs::create_directories(corpus / "csv");
  io::CsvWriter out((corpus / "csv" / "sbg-canonical.csv").string(), log->columns());
  std::vector<double> row;
  for (int i = 0; i < 40 && log->next(row); ++i) out.row(row);
  out.commit();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_seeds SOURCE_DIR CORPUS_DIR\n");
    return 2;
  }
  try {
    checkpoints(argv[1], argv[2]);
    dtypes(argv[2]);
    canonical_csv(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
