#pragma once

#include <vector>

namespace orca::common {
class TaskBase;
}
namespace orca::task {
class GenericTask;
}

namespace orca::optim {

/// The pairwise priorities of ResolutionStrategy::Generalized: for each
/// ordered pair of tasks, alpha(lower, higher) in [0, 1], how strictly
/// `higher` is above `lower` (1: `lower` acts only where it leaves `higher`
/// untouched; 0: no priority, the two are weighted together).
///
/// A pair never set follows the priority levels: 1 when higher's level is
/// above lower's (a smaller number), else 0. A new value is reached over a
/// transition duration along (1 - cos(pi s)) / 2, s from 0 to 1, so that
/// alpha and its rate are continuous at both ends.
class PairwisePriorities {
public:
    /// From the current value to `value` over `duration` seconds (0: at once).
    void set(const task::GenericTask& higher, const task::GenericTask& lower, double value, double duration);
    double get(const task::GenericTask& higher, const task::GenericTask& lower) const;
    bool inTransition() const;
    /// Moves every transition on by dt. No allocation.
    void advance(double dt);
    /// Drops the pairs of a task that left the controller.
    void forget(const common::TaskBase& task);

private:
    struct Pair {
        const task::GenericTask* higher;
        const task::GenericTask* lower;
        double from, to, value, duration, elapsed;
    };
    Pair* find(const task::GenericTask& higher, const task::GenericTask& lower);
    const Pair* find(const task::GenericTask& higher, const task::GenericTask& lower) const;

    std::vector<Pair> pairs_;
};

} // namespace orca::optim
