#pragma once

namespace orca::optim {

/// How tasks are combined:
/// - OneLevelWeighted: one QP, the cost is the weighted sum of every task;
/// - MultiLevelWeighted: strict priority levels, one QP per level;
/// - Generalized: continuous pairwise priorities in [0, 1].
enum class ResolutionStrategy { OneLevelWeighted, MultiLevelWeighted, Generalized };

const char* toString(ResolutionStrategy strategy);

} // namespace orca::optim
