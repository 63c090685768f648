#include <orca/common/Error.h>
#include <orca/locomotion/WalkSchedule.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace orca::locomotion {

namespace {
void checkTiming(const WalkTiming& timing)
{
    for (double d : {timing.single_support, timing.double_support, timing.start, timing.end})
        if (!(d > 0.0 && std::isfinite(d)))
            throw Error("walk timing: a phase of " + std::to_string(d) + " s: expected every duration > 0");
}
} // namespace

WalkSchedule::WalkSchedule(int steps, const WalkTiming& timing) : timing_(timing)
{
    checkTiming(timing);
    phases_.push_back({Kind::Start, -1, 0.0, timing.start});
    appendSteps(0, steps);
}

WalkSchedule WalkSchedule::replacedAt(double t, int steps, const WalkTiming& timing) const
{
    checkTiming(timing);
    WalkSchedule replaced;
    replaced.timing_ = timing;
    const auto& current = phaseAt(t);
    // A single support's double support belongs to its step, kept.
    const int kept = static_cast<int>(&current - phases_.data()) + (current.kind == Kind::Single ? 2 : 1);
    replaced.phases_.assign(phases_.begin(), phases_.begin() + kept);
    if (current.kind == Kind::End) {
        auto& end = replaced.phases_.back();
        end.duration = std::max(0.0, t - end.begin);
        replaced.phases_.push_back({Kind::Start, current.step, end.begin + end.duration, timing.start});
    }
    replaced.appendSteps(current.step + 1, steps);
    return replaced;
}

void WalkSchedule::appendSteps(int first, int steps)
{
    double t = phases_.back().begin + phases_.back().duration;
    const auto add = [&](Kind kind, int step, double duration) {
        phases_.push_back({kind, step, t, duration});
        t += duration;
    };
    for (int k = first; k < first + steps; ++k) {
        add(Kind::Single, k, timing_.single_support);
        add(Kind::Double, k, timing_.double_support);
    }
    add(Kind::End, first + steps - 1, timing_.end);
}

const WalkSchedule::Phase& WalkSchedule::phaseAt(double t) const
{
    // The last phase that begins at or before t.
    const auto after = std::upper_bound(phases_.begin(), phases_.end(), t,
                                        [](double time, const Phase& phase) { return time < phase.begin; });
    return after == phases_.begin() ? phases_.front() : *(after - 1);
}

} // namespace orca::locomotion
