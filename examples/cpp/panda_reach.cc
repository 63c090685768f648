// A Panda arm reaching a Cartesian target under ORCA's torque control.
//
// The robot is simulated by integrating Pinocchio's forward dynamics (ABA)
// at 1 kHz; each cycle the controller gets the measured state and returns
// the joint torques, which the simulation applies as they are.
//
//   panda_reach [--duration S] [--max-final-error M]
//
// prints the end-effector error over time; with --max-final-error it exits
// with status 1 when the final position error exceeds M metres.
#include "PandaReachScenario.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace orca;

int main(int argc, char** argv)
{
    double duration = 3.0;
    double max_final_error = -1.0;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--duration")
            duration = std::atof(argv[i + 1]);
        else if (arg == "--max-final-error")
            max_final_error = std::atof(argv[i + 1]);
        else {
            std::fprintf(stderr, "unknown option %s\nusage: %s [--duration S] [--max-final-error M]\n", argv[i], argv[0]);
            return 2;
        }
    }
    const double dt = 0.001;
    examples::PandaReachScenario scenario;
    Eigen::Matrix4d target = scenario.start_pose;
    target.topRightCorner<3, 1>() += Eigen::Vector3d(0.10, 0.15, -0.10);
    scenario.servo->setDesiredPose(target);

    double position_error = 0.0, orientation_error = 0.0;
    int failures = 0;
    const int steps = static_cast<int>(duration / dt + 0.5);
    std::printf("%8s %18s %20s\n", "time [s]", "position err [mm]", "orientation err [rad]");
    for (int k = 0; k <= steps; ++k) {
        const double t = k * dt;
        scenario.robot->setRobotState(scenario.q, scenario.v);
        if (!scenario.controller->update(t, dt))
            ++failures;

        const math::Vector6d error = math::poseError(target, scenario.robot->getTransform(scenario.kHand));
        position_error = error.head<3>().norm();
        orientation_error = error.tail<3>().norm();
        if (k % 250 == 0)
            std::printf("%8.3f %18.4f %20.6f\n", t, 1e3 * position_error, orientation_error);
        scenario.simulate(scenario.controller->getJointTorqueCommand(), dt);
    }
    std::printf("final position error %.4f mm, orientation error %.2e rad, %d solver failures\n",
                1e3 * position_error, orientation_error, failures);
    if (max_final_error >= 0.0 && (position_error > max_final_error || failures > 0)) {
        std::printf("FAILED: expected a final position error below %.4f mm and no failure\n", 1e3 * max_final_error);
        return 1;
    }
    return 0;
}
