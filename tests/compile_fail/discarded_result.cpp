// A Result thrown away loses its error: discarding one is a diagnostic (Result is [[nodiscard]]),
// and (void) says it is meant.
#include <orient/result.hpp>

orient::Result<int> parse_frame_count();

void caller() {
#ifdef ORIENT_ACCEPTED
    (void)parse_frame_count();
#else
    parse_frame_count();
#endif
}
