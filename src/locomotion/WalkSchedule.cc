#include <orca/common/Error.h>
#include <orca/locomotion/WalkSchedule.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace orca::locomotion {

WalkSchedule::WalkSchedule(int steps, const WalkTiming& timing) : timing_(timing)
{
    for (double d : {timing.single_support, timing.double_support, timing.start, timing.end})
        if (!(d > 0.0 && std::isfinite(d)))
            throw Error("walk timing: a phase of " + std::to_string(d) + " s: expected every duration > 0");
    double t = 0.0;
    const auto add = [&](Kind kind, int step, double duration) {
        phases_.push_back({kind, step, t, duration});
        t += duration;
    };
    add(Kind::Start, -1, timing.start);
    for (int k = 0; k < steps; ++k) {
        add(Kind::Single, k, timing.single_support);
        add(Kind::Double, k, timing.double_support);
    }
    add(Kind::End, steps - 1, timing.end);
}

const WalkSchedule::Phase& WalkSchedule::phaseAt(double t) const
{
    // The last phase that begins at or before t.
    const auto after = std::upper_bound(phases_.begin(), phases_.end(), t,
                                        [](double time, const Phase& phase) { return time < phase.begin; });
    return after == phases_.begin() ? phases_.front() : *(after - 1);
}

} // namespace orca::locomotion
