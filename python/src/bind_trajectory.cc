// orca.trajectory: min-jerk reference generators.
#include "bindings.h"

#include <tuple>

namespace orca::python {

using trajectory::MinJerkPoseTrajectory;
using trajectory::MinJerkTrajectory;
using namespace nb::literals;

void bindTrajectory(nb::module_& m)
{
    nb::class_<MinJerkTrajectory>(
        m, "MinJerkTrajectory",
        "x(t) = x0 + (x1 - x0) s(t/T), s(u) = 10u^3 - 15u^4 + 6u^5: from rest to rest in T seconds.")
        .def(nb::init<const Eigen::VectorXd&, const Eigen::VectorXd&, double>(), "start"_a, "end"_a, "duration"_a)
        .def("getDuration", &MinJerkTrajectory::getDuration)
        .def(
            "evaluate",
            [](const MinJerkTrajectory& traj, double t) {
                const auto n = traj.getStart().size();
                Eigen::VectorXd p(n), v(n), a(n);
                traj.evaluate(t, p, v, a);
                return std::make_tuple(p, v, a);
            },
            "t"_a, "(position, velocity, acceleration) at t seconds from the start.")
        .def("position", &MinJerkTrajectory::position, "t"_a);

    nb::class_<MinJerkPoseTrajectory>(
        m, "MinJerkPoseTrajectory",
        "Min-jerk between two poses (4x4): min-jerk position, rotation about the fixed axis of R0'R1; twists "
        "[linear; angular] in world axes.")
        .def(nb::init<const Eigen::Matrix4d&, const Eigen::Matrix4d&, double>(), "start"_a, "end"_a, "duration"_a)
        .def("getDuration", &MinJerkPoseTrajectory::getDuration)
        .def("evaluate", &samplePose<MinJerkPoseTrajectory, &MinJerkPoseTrajectory::evaluate>, "t"_a,
             "(pose 4x4, velocity 6, acceleration 6) at t seconds from the start.")
        .def("pose", &MinJerkPoseTrajectory::pose, "t"_a);
}

} // namespace orca::python
