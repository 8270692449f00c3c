#pragma once
/// ORIENT_ASSERT checks a documented precondition in checked builds of orient (configured with
/// `-DORIENT_CHECKED=ON`, as the debug and asan presets are; `ORIENT_CHECKED_BUILD` in the
/// generated orient/config.hpp). In other builds it compiles to nothing. Being the build's
/// property, it is the same in every translation unit and in the compiled library, so an
/// inline function (`rotate`) and a compiled one (`slerp`) check alike, and no two units see
/// different definitions of one inline function. The math core never throws and never logs; a
/// failed assertion prints the condition and aborts.
#include <orient/config.hpp>

#if defined(ORIENT_CHECKED) && !ORIENT_CHECKED_BUILD
#error "ORIENT_CHECKED is a property of orient's build, not of one file: configure orient with -DORIENT_CHECKED=ON (the debug and asan presets do) instead of defining it here"
#endif

#if ORIENT_CHECKED_BUILD
#include <cstdio>
#include <cstdlib>
#define ORIENT_ASSERT(cond, msg)                                                                                  \
    do {                                                                                                          \
        if (!(cond)) {                                                                                            \
            std::fprintf(stderr, "%s:%d: orient precondition failed: %s (%s)\n", __FILE__, __LINE__, #cond, msg); \
            std::abort();                                                                                         \
        }                                                                                                         \
    } while (false)
#else
#define ORIENT_ASSERT(cond, msg) ((void)0)
#endif
