#pragma once
/// \file accuracy.hpp
/// Which tier of a function: `accurate` (the default: float computed in double and rounded
/// once, the bounds of docs/accuracy.md) or `fast` (float computed in float with the peers'
/// cheaper algorithms, aiming never to be slower than Eigen or GLM: docs/performance.md
/// measures it and names each case where it is; bounds per function). The batch
/// functions (`orient/batch.hpp`) and the scalar ones (`orient/fast.hpp`) take the same tag.

namespace orient {

/// Which tier an operation computes in: `accurate` (the default: orient's accuracy, docs/accuracy.md) or `fast` (the peers' algorithms, a few ε more error; orient/fast.hpp).
enum class Accuracy : unsigned char { accurate, fast };

}  // namespace orient
