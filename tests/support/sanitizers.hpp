#pragma once
// WAVEDIR_TEST_UNDER_ASAN is defined when this translation unit is built with AddressSanitizer
// (the tests and the CLI they run are built together). GCC defines __SANITIZE_ADDRESS__; clang
// 14 does not, and answers __has_feature(address_sanitizer) instead.
#if defined(__SANITIZE_ADDRESS__)
#define WAVEDIR_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WAVEDIR_TEST_UNDER_ASAN 1
#endif
#endif
