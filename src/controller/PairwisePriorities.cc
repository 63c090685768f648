#include "controller/PairwisePriorities.h"

#include <orca/task/GenericTask.h>

#include <algorithm>
#include <cmath>

namespace orca::optim {

namespace {
double byLevels(const task::GenericTask& higher, const task::GenericTask& lower)
{
    return higher.getPriorityLevel() < lower.getPriorityLevel() ? 1.0 : 0.0;
}
} // namespace

const PairwisePriorities::Pair* PairwisePriorities::find(const task::GenericTask& higher,
                                                 const task::GenericTask& lower) const
{
    for (const auto& pair : pairs_)
        if (pair.higher == &higher && pair.lower == &lower)
            return &pair;
    return nullptr;
}

PairwisePriorities::Pair* PairwisePriorities::find(const task::GenericTask& higher, const task::GenericTask& lower)
{
    return const_cast<Pair*>(static_cast<const PairwisePriorities&>(*this).find(higher, lower));
}

void PairwisePriorities::set(const task::GenericTask& higher, const task::GenericTask& lower, double value,
                         double duration)
{
    const double current = get(higher, lower);
    const Pair updated{&higher, &lower, current, value, duration > 0.0 ? current : value, duration, 0.0};
    if (Pair* pair = find(higher, lower))
        *pair = updated;
    else
        pairs_.push_back(updated);
}

double PairwisePriorities::get(const task::GenericTask& higher, const task::GenericTask& lower) const
{
    const Pair* pair = find(higher, lower);
    return pair ? pair->value : byLevels(higher, lower);
}

bool PairwisePriorities::inTransition() const
{
    return std::any_of(pairs_.begin(), pairs_.end(), [](const Pair& p) { return p.value != p.to; });
}

void PairwisePriorities::advance(double dt)
{
    if (!(std::isfinite(dt) && dt > 0.0))
        return; // as the lifecycle ramps: a bad period does not move them
    for (auto& pair : pairs_) {
        if (pair.value == pair.to)
            continue;
        pair.elapsed += dt;
        if (pair.elapsed >= pair.duration) {
            pair.value = pair.to;
            continue;
        }
        const double s = pair.elapsed / pair.duration;
        pair.value = pair.from + (pair.to - pair.from) * 0.5 * (1.0 - std::cos(M_PI * s));
    }
}

void PairwisePriorities::forget(const common::TaskBase& task)
{
    pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                                [&](const Pair& p) {
                                    return static_cast<const common::TaskBase*>(p.higher) == &task ||
                                           static_cast<const common::TaskBase*>(p.lower) == &task;
                                }),
                 pairs_.end());
}

} // namespace orca::optim
