#pragma once
// Whether this test binary is built with AddressSanitizer. ASan reserves terabytes of shadow
// address space at start-up, so an address-space limit (RLIMIT_AS) makes every allocation of an
// instrumented process fail: the memory-bound checks then run without the limit (the sanitizer
// build checks the behaviour; the Release build checks the bound).
namespace sailforce::test {
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif
}  // namespace sailforce::test
