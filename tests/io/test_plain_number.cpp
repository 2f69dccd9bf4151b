#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "wavedir/io/plain_number.hpp"

using wavedir::io::is_plain_finite_number;

namespace {

// What CsvReader's full parse says of a cell: read whole by from_chars, finite (an underflow
// reads as zero or a denormal, finite too).
bool reads_finite(const std::string& cell) {
  double value = 0.0;
  const auto [stop, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (stop != cell.data() + cell.size()) return false;
  if (error == std::errc::result_out_of_range) return std::isfinite(std::strtod(cell.c_str(), nullptr));
  return error == std::errc() && std::isfinite(value);
}

// Both forms of the check: the scalar one, and the vector one with the cell's bytes followed by
// the given padding (so that 32 bytes may be read).
void check_both(const std::string& cell, bool expected) {
  INFO("cell '" << cell << "'");
  CHECK(is_plain_finite_number(cell) == expected);
  const std::string padded = cell + std::string(40, '7');
  CHECK(is_plain_finite_number(std::string_view(padded.data(), cell.size()), padded.data() + padded.size()) == expected);
  const std::string comma = cell + std::string(40, ',');
  CHECK(is_plain_finite_number(std::string_view(comma.data(), cell.size()), comma.data() + comma.size()) == expected);
}

}  // namespace

TEST_CASE("is_plain_finite_number accepts plain decimal numbers", "[io][csv]") {
  for (const char* cell : {"0", "-0", "7", "12.5", "-0.19384898662227487", "0.00016688259817085308", "49.89035225895777",
                           "00012", "1e5", "1E+5", "-2.5e-310", "1e-400", "3.25e299", "12345678901234567890123456789012",
                           "1234567890123456789012345678901.5"})
    check_both(cell, true);
}

TEST_CASE("is_plain_finite_number leaves every other cell to the full parse", "[io][csv]") {
  for (const char* cell : {"", "-", ".", "-.", ".5", "-.5", "5.", "1..2", "1.2.3", "--1", "1-", "+1", " 1", "1 ", "\"1\"",
                           "nan", "NaN", "inf", "-inf", "infinity", "1e", "1e+", "1e1000", "1e301", "3.25e300", "9e300x", "1.5m", "0x10",
                           "1,5", "1e5.5", "e5", "1ee5", "1e-5-", "1.e5"})
    check_both(cell, false);
  // Valid but possibly infinite: more than 300 integer digits.
  check_both(std::string(301, '9'), false);
  check_both(std::string(300, '9'), true);
}

TEST_CASE("is_plain_finite_number agrees with from_chars wherever it accepts", "[io][csv]") {
  // Random strings over the characters of numbers: an accepted cell always reads whole to a
  // finite value (a rejected one may be valid too: it is parsed in full then).
  std::mt19937 rng(7);
  const char alphabet[] = "0123456789.-+eE ";
  std::int64_t accepted = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string cell(rng() % 34, ' ');
    for (auto& c : cell) c = alphabet[rng() % (sizeof alphabet - 1)];
    const bool plain = is_plain_finite_number(cell);
    const std::string padded = cell + std::string(32, '5');
    REQUIRE(is_plain_finite_number(std::string_view(padded.data(), cell.size()), padded.data() + padded.size()) == plain);
    if (plain) {
      ++accepted;
      INFO("cell '" << cell << "'");
      REQUIRE(reads_finite(cell));
    }
  }
  // And every shortest text of a finite double is plain.
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t bits = (static_cast<std::uint64_t>(rng()) << 32) | rng();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value) || std::abs(value) >= 1e300) continue;
    char text[32];
    const std::string cell(text, std::to_chars(text, text + sizeof text, value).ptr);
    INFO("cell '" << cell << "'");
    REQUIRE(is_plain_finite_number(cell));
  }
  CHECK(accepted > 100);
}
