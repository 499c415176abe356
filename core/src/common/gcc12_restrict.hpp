#pragma once
// g++ 12 at -O3 reports a false -Wrestrict inside libstdc++ where it inlines
// `"literal" + std::string&&` (a known GCC 12 bug; the concatenation is ordinary and correct).
// These bracket the few functions where it fires, on GCC 12 only; every other warning stays.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#define GP_GCC12_FALSE_RESTRICT_BEGIN \
    _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wrestrict\"")
#define GP_GCC12_FALSE_RESTRICT_END _Pragma("GCC diagnostic pop")
#else
#define GP_GCC12_FALSE_RESTRICT_BEGIN
#define GP_GCC12_FALSE_RESTRICT_END
#endif
