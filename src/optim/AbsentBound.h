#pragma once

namespace orca::optim {

/// A bound beyond +-1e20 is absent, for every backend and check of the
/// optim module (qpOASES' INFTY): ProxQP gets such bounds clamped there,
/// eiquadprog and the active-set guess leave them out, DAQP gets its own 1e30.
constexpr double kInfiniteBound = 1e20;

} // namespace orca::optim
