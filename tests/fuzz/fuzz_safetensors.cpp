// libFuzzer target: the safetensors reader (io::SafetensorsFile::parse, what load() runs on a
// file's bytes). An accepted file must hand out every tensor with its own dtype and shape, and
// must survive serialize() and parse() unchanged.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "wavedir/io/safetensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  return wavedir::fuzz::run_one([&] {
    const auto file = wavedir::io::SafetensorsFile::parse(bytes, "fuzz.safetensors");
    for (const auto& [name, tensor] : file.tensors) {
      const auto& got = file.get(name, tensor.dtype, tensor.shape);
      if (got.bytes.size() != static_cast<std::size_t>(got.numel()) * wavedir::io::dtype_size(got.dtype)) std::abort();
    }
    const auto again = wavedir::io::SafetensorsFile::parse(file.serialize(), "fuzz.safetensors (rewritten)");
    if (again.metadata != file.metadata || again.tensors.size() != file.tensors.size()) std::abort();
    for (const auto& [name, tensor] : file.tensors) {
      const auto& other = again.tensors.at(name);
      if (other.dtype != tensor.dtype || other.shape != tensor.shape || other.bytes != tensor.bytes) std::abort();
    }
  });
}
