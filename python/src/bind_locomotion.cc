// orca.locomotion: footstep plans, the walk's schedule, the DCM CoM pattern, swing trajectories.
#include "bindings.h"

namespace orca::python {

using namespace nb::literals;
using namespace orca::locomotion;

void bindLocomotion(nb::module_& m)
{
    nb::enum_<Side>(m, "Side").value("Left", Side::Left).value("Right", Side::Right);
    m.def("other", &other, "side"_a, "The other foot.");

    nb::class_<Footstep>(m, "Footstep", "A foot placed on the ground: side, and the sole frame's pose (4x4).")
        .def(nb::init<>())
        .def("__init__", [](Footstep* f, Side side, const Eigen::Matrix4d& pose) { new (f) Footstep{side, pose}; },
             "side"_a, "pose"_a)
        .def_rw("side", &Footstep::side)
        .def_rw("pose", &Footstep::pose);

    nb::class_<FootstepPlan>(m, "FootstepPlan",
                             "Where the feet go: their start poses, then one footstep per step, alternating. "
                             "walk() makes a straight or turning walk whose last step brings the feet level.")
        .def(nb::init<const Eigen::Matrix4d&, const Eigen::Matrix4d&, std::vector<Footstep>>(), "left_start"_a,
             "right_start"_a, "steps"_a)
        .def_static("walk", &FootstepPlan::walk, "left_start"_a, "right_start"_a, "steps"_a, "length"_a, "width"_a,
                    "turn"_a = 0.0, "first"_a = Side::Right)
        .def("start", &FootstepPlan::start, "side"_a)
        .def("steps", &FootstepPlan::steps)
        .def("size", &FootstepPlan::size)
        .def("footAfter", &FootstepPlan::footAfter, "side"_a, "count"_a,
             "Where `side` stands after `count` steps (0: its start).")
        .def("followedBy", &FootstepPlan::followedBy, "kept"_a, "next"_a,
             "This plan's first `kept` steps, then `next`'s (which starts where the feet stand after them).");

    nb::class_<WalkTiming>(m, "WalkTiming", "How long each phase of a walk lasts (s).")
        .def(nb::init<>())
        .def_rw("single_support", &WalkTiming::single_support)
        .def_rw("double_support", &WalkTiming::double_support)
        .def_rw("start", &WalkTiming::start)
        .def_rw("end", &WalkTiming::end);

    nb::class_<WalkSchedule> schedule(m, "WalkSchedule",
                                      "The phases of a walk: the start, a single and a double support per step, "
                                      "the end.");
    nb::enum_<WalkSchedule::Kind>(schedule, "Kind")
        .value("Start", WalkSchedule::Kind::Start)
        .value("Single", WalkSchedule::Kind::Single)
        .value("Double", WalkSchedule::Kind::Double)
        .value("End", WalkSchedule::Kind::End);
    nb::class_<WalkSchedule::Phase>(schedule, "Phase")
        .def_ro("kind", &WalkSchedule::Phase::kind)
        .def_ro("step", &WalkSchedule::Phase::step)
        .def_ro("begin", &WalkSchedule::Phase::begin)
        .def_ro("duration", &WalkSchedule::Phase::duration)
        .def("progress", &WalkSchedule::Phase::progress, "t"_a);
    schedule.def(nb::init<int, const WalkTiming&>(), "steps"_a, "timing"_a)
        .def("phases", &WalkSchedule::phases)
        .def("phaseAt", &WalkSchedule::phaseAt, "t"_a, nb::rv_policy::copy)
        .def("replacedAt", &WalkSchedule::replacedAt, "t"_a, "steps"_a, "timing"_a,
             "Its phases up to the one at t, then `steps` more steps, then the end.")
        .def("stepsKept", &WalkSchedule::stepsKept, "t"_a, "The steps started before t.")
        .def("timing", &WalkSchedule::timing)
        .def("duration", &WalkSchedule::duration);

    nb::class_<DcmComPattern::Sample>(m, "ComSample", "The CoM (position, velocity, acceleration), ZMP and DCM at a time.")
        .def_ro("com", &DcmComPattern::Sample::com)
        .def_ro("com_velocity", &DcmComPattern::Sample::com_velocity)
        .def_ro("com_acceleration", &DcmComPattern::Sample::com_acceleration)
        .def_ro("zmp", &DcmComPattern::Sample::zmp)
        .def_ro("dcm", &DcmComPattern::Sample::dcm);
    nb::class_<DcmComPattern> pattern(m, "DcmComPattern",
                                      "The CoM pattern of a walk on the linear inverted pendulum, through its "
                                      "divergent component of motion, from a piecewise-linear ZMP over the planned "
                                      "feet; in closed form.");
    nb::enum_<DcmComPattern::Reshaping>(pattern, "Reshaping")
        .value("PhaseUnderWay", DcmComPattern::Reshaping::PhaseUnderWay)
        .value("NextPhase", DcmComPattern::Reshaping::NextPhase);
    pattern
        .def(nb::init<const FootstepPlan&, const WalkSchedule&, const Eigen::Vector3d&, double, const Eigen::Vector2d&>(),
             "plan"_a, "schedule"_a, "com_start"_a, "gravity"_a, "zmp_offset"_a = Eigen::Vector2d::Zero())
        .def("sample",
             [](const DcmComPattern& p, double t) {
                 DcmComPattern::Sample s;
                 p.sample(t, s);
                 return s;
             },
             "t"_a)
        .def("continuedAt", &DcmComPattern::continuedAt, "t"_a, "plan"_a, "schedule"_a, "where"_a,
             "This pattern replaced at t by one over a plan and schedule that keep its steps and phases up to t; "
             "the ZMP, DCM and CoM continuous at t, the ZMP moved off the new plan's in `where`.")
        .def("omega", &DcmComPattern::omega)
        .def("schedule", &DcmComPattern::schedule, nb::rv_policy::reference_internal);

    nb::class_<SwingTrajectory>(m, "SwingTrajectory",
                                "A swing foot from lift-off to touch-down: min-jerk in the plane and in rotation, an "
                                "arc of the given lift, at rest at both ends.")
        .def(nb::init<const Eigen::Matrix4d&, const Eigen::Matrix4d&, double, double>(), "start"_a, "end"_a,
             "lift"_a, "duration"_a)
        .def("sample", &samplePose<SwingTrajectory, &SwingTrajectory::sample>, "t"_a,
             "(pose, velocity, acceleration) at t, [linear; angular] in world axes.")
        .def("getDuration", &SwingTrajectory::getDuration);

    nb::class_<WalkingController>(m, "WalkingController",
                                  "Walks a biped along a footstep plan by driving a controller's CoM task (the DCM "
                                  "pattern with a balance feedback), feet tasks (the swings), contacts (released "
                                  "before lift-off, made at touch-down) and torso task; update(t) before each "
                                  "controller update.")
        .def("__init__",
             [](WalkingController* w, std::shared_ptr<task::CoMTask> com, std::shared_ptr<task::CartesianTask> left_foot,
                std::shared_ptr<task::CartesianTask> right_foot, std::shared_ptr<constraint::Contact> left_contact,
                std::shared_ptr<constraint::Contact> right_contact, std::shared_ptr<task::CartesianTask> torso) {
                 new (w) WalkingController({com, left_foot, right_foot, left_contact, right_contact, torso});
             },
             "com"_a, "left_foot"_a, "right_foot"_a, "left_contact"_a, "right_contact"_a, "torso"_a = nullptr)
        .def("walk", &WalkingController::walk, "plan"_a, "timing"_a, "lift"_a, "start_time"_a)
        .def("replace", &WalkingController::replace, "plan"_a, "t"_a,
             "Replaces the walk under way at t by `plan` from the next step (the steps started are kept).")
        .def("stepsKept", &WalkingController::stepsKept, "t"_a)
        .def("nextWalk", &WalkingController::nextWalk, "t"_a, "steps"_a, "length"_a, "width"_a, "turn"_a = 0.0,
             "A walk from where the feet stand after the steps a replacement at t keeps.")
        .def("setDcmGain", &WalkingController::setDcmGain, "gain"_a)
        .def("getDcmGain", &WalkingController::getDcmGain)
        .def("update", &WalkingController::update, "t"_a)
        .def("isWalking", &WalkingController::isWalking, "t"_a)
        .def("hasPlan", &WalkingController::hasPlan)
        .def("plan", &WalkingController::plan)
        .def("pattern", &WalkingController::pattern, nb::rv_policy::reference_internal)
        .def("startTime", &WalkingController::startTime)
        .def("getCommandedZmp", &WalkingController::getCommandedZmp);
}

} // namespace orca::python
