#pragma once
#include <cstdio>

namespace orient::cli {
/// `orient demo`: one orientation in every representation and all 24 Euler conventions,
/// then a worked gimbal-lock case. Returns the exit status.
int run_demo(std::FILE* out);
}  // namespace orient::cli
