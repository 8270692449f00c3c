#pragma once
/// ORIENT_ASSERT checks a documented precondition in checked builds (ORIENT_CHECKED defined,
/// as the debug and asan presets do). In other builds it compiles to nothing. The math core
/// never throws and never logs; a failed assertion prints the condition and aborts.
#if defined(ORIENT_CHECKED)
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
