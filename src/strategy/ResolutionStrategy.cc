#include <orca/strategy/ResolutionStrategy.h>

namespace orca::optim {

const char* toString(ResolutionStrategy strategy)
{
    switch (strategy) {
    case ResolutionStrategy::OneLevelWeighted: return "OneLevelWeighted";
    case ResolutionStrategy::MultiLevelWeighted: return "MultiLevelWeighted";
    case ResolutionStrategy::Generalized: return "Generalized";
    }
    return "unknown";
}

} // namespace orca::optim
