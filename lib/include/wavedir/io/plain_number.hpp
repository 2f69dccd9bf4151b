#pragma once
// Whether a CSV cell is plainly a finite decimal number, told without converting it: a stage
// that never reads a column's values still checks its cells (a bad cell is an error, a
// non-finite one drops the row) at a fraction of the cost of std::from_chars.
#include <cstdint>
#include <cstring>
#include <string_view>

#ifdef __AVX2__
#include <immintrin.h>
#endif

namespace wavedir::io {

namespace detail {

inline bool eight_digits(const char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, 8);
  // Each byte is 0x30 to 0x39: its high nibble is 3, and adding 6 does not carry into it.
  return ((word & 0xF0F0F0F0F0F0F0F0ULL) | (((word + 0x0606060606060606ULL) & 0xF0F0F0F0F0F0F0F0ULL) >> 4)) ==
         0x3333333333333333ULL;
}

inline const char* skip_digits(const char* p, const char* end) {
  while (end - p >= 8 && eight_digits(p)) p += 8;
  while (p != end && static_cast<unsigned char>(*p - '0') < 10) ++p;
  return p;
}

}  // namespace detail

// True when `cell` is -?D+(.D+)?([eE][+-]?D{1,3})? with D a decimal digit and a magnitude
// below 1e301: text that std::from_chars reads whole to a finite value. False for anything
// else, including numbers that are valid but not in that form (" 1", "+1", ".5", "1.", "inf",
// "1e1000"): those are for the caller's full parse, so a false says nothing about validity.
inline bool is_plain_finite_number(std::string_view cell) {
  const char* p = cell.data();
  const char* const end = p + cell.size();
  if (p != end && *p == '-') ++p;
  const char* const integer = p;
  p = detail::skip_digits(p, end);
  const std::ptrdiff_t integer_digits = p - integer;  // leading zeros counted: an upper bound
  if (integer_digits == 0) return false;
  if (p != end && *p == '.') {
    const char* const fraction = ++p;
    p = detail::skip_digits(p, end);
    if (p == fraction) return false;
  }
  if (p == end) return integer_digits <= 300;
  if (*p != 'e' && *p != 'E') return false;
  ++p;
  bool negative = false;
  if (p != end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  const char* const exponent_start = p;
  int exponent = 0;
  for (; p != end && p - exponent_start < 3 && static_cast<unsigned char>(*p - '0') < 10; ++p) exponent = exponent * 10 + (*p - '0');
  if (p != end || p == exponent_start) return false;
  // An underflow is finite too (zero or a denormal); only a large exponent may overflow.
  return negative || integer_digits + exponent <= 300;
}

// The same where the 32 bytes from cell.data() may be read (`readable_end`: how far): a cell of
// at most 32 bytes without an exponent is then classified in one vector pass with no loop.
inline bool is_plain_finite_number(std::string_view cell, const char* readable_end) {
#ifdef __AVX2__
  if (cell.size() <= 32 && readable_end - cell.data() >= 32) {
    const __m256i bytes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cell.data()));
    const __m256i offset = _mm256_sub_epi8(bytes, _mm256_set1_epi8('0'));
    const __m256i nine = _mm256_set1_epi8(9);
    const auto mask = [](__m256i m) { return static_cast<std::uint32_t>(_mm256_movemask_epi8(m)); };
    const std::uint32_t live = cell.size() == 32 ? ~0u : (1u << cell.size()) - 1;
    const std::uint32_t digit = mask(_mm256_cmpeq_epi8(_mm256_min_epu8(offset, nine), offset)) & live;
    const std::uint32_t dot = mask(_mm256_cmpeq_epi8(bytes, _mm256_set1_epi8('.'))) & live;
    const std::uint32_t minus = mask(_mm256_cmpeq_epi8(bytes, _mm256_set1_epi8('-'))) & live;
    // Only digits, a leading '-', at most one '.' and that between two digits, some digit.
    const bool plain = (digit | dot | minus) == live && (minus & ~1u) == 0 && (dot & (dot - 1)) == 0 &&
                       (dot == 0 || ((digit & (dot >> 1)) != 0 && (digit & (dot << 1)) != 0)) && digit != 0;
    if (plain) return true;
  }
#else
  (void)readable_end;
#endif
  return is_plain_finite_number(cell);
}

}  // namespace wavedir::io
