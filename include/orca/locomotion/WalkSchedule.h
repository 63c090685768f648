#pragma once

#include <orca/locomotion/FootstepPlan.h>

#include <vector>

namespace orca::locomotion {

/// How long each phase of a walk lasts (s).
struct WalkTiming {
    double single_support = 0.8; ///< one foot swinging
    double double_support = 0.2; ///< both feet down, the weight moving from one to the other
    double start = 1.0;          ///< both feet down before the first step, the weight moving to the first stance foot
    double end = 2.0;            ///< both feet down after the last step, the CoM coming to rest between them
};

/// The phases of a walk in time: the start, then per step a single support
/// (the step's foot swinging, the other standing) and a double support (the
/// step's foot down, the weight moving onto it), then the end. A walk
/// replaced while under way keeps its phases up to the current one and
/// continues with the new steps' (replacedAt). Made once; phaseAt() is for
/// the control loop (no allocation).
class WalkSchedule {
public:
    enum class Kind { Start, Single, Double, End };
    struct Phase {
        Kind kind = Kind::Start;
        /// The footstep the phase belongs to: a start's is the one before the
        /// step it leads to (-1 before the first).
        int step = -1;
        double begin = 0.0, duration = 0.0;
        double progress(double t) const { return duration > 0.0 ? (t - begin) / duration : 1.0; }
        /// The footsteps landed during the phase: its step's once it is down.
        int stepsDone() const { return kind == Kind::Single ? step : step + 1; }
    };

    WalkSchedule() = default;
    /// orca::Error for a duration that is not > 0 and finite.
    WalkSchedule(int steps, const WalkTiming& timing);

    /// This schedule replaced at t: its phases up to the one at t (and a
    /// single support's double support), then `steps` more steps with
    /// `timing`, then the end. An end phase under way at t is cut there and
    /// followed by a start (the weight moving to the first new step's
    /// stance foot). orca::Error for a bad timing.
    WalkSchedule replacedAt(double t, int steps, const WalkTiming& timing) const;
    /// The steps a replacement at t keeps: those started before t.
    int stepsKept(double t) const { return phaseAt(t).step + 1; }

    const std::vector<Phase>& phases() const { return phases_; }
    /// The phase at t (the start's before 0, the end's after the end).
    const Phase& phaseAt(double t) const;
    double duration() const { return phases_.back().begin + phases_.back().duration; }
    const WalkTiming& timing() const { return timing_; }

private:
    /// Appends `steps` steps numbered from `first`, then the end.
    void appendSteps(int first, int steps);

    WalkTiming timing_; ///< the last steps'
    std::vector<Phase> phases_;
};

} // namespace orca::locomotion
