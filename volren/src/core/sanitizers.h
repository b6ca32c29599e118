// sanitizers.h - which sanitizer this translation unit is built with, for code whose
// behaviour must change under one (AddressSanitizer replaces malloc and free).
#pragma once

namespace volren {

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

}  // namespace volren
