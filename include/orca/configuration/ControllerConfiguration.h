#pragma once

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace orca::robot {
class RobotModel;
}
namespace orca::optim {
class Controller;
}

namespace orca::common {

class ConfigurationNode;

/// A robot and its controller built from YAML, the format C++ and Python
/// users share:
///
///   robot:
///     urdf_url: package://example-robot-data/robots/panda_description/urdf/panda.urdf
///     base_type: fixed            # or floating
///     base_frame: panda_link0     # optional
///     gravity: [0, 0, -9.81]      # optional
///     home_posture: [...]         # optional, one entry per degree of freedom
///   controller:
///     name: controller
///     resolution_strategy: OneLevelWeighted
///     qp_solver: eiquadprog       # (the default) or proxqp, qpOASES, daqp
///     remove_gravity_torques: false
///     tasks:                      # each: name, type (a Factory name), then its parameters
///       - {name: reach, type: CartesianTask, weight: 1, servo: {control_frame: panda_hand, kp: 100, kd: 20}}
///     constraints:
///       - {name: torque_limits, type: JointTorqueLimitConstraint}
///
/// Every problem (unknown type or key, value of the wrong type or size,
/// unknown frame, bad URDF) is reported with its YAML path, all at once.
struct ControllerConfiguration {
    std::shared_ptr<robot::RobotModel> robot;
    std::shared_ptr<optim::Controller> controller;
    /// The posture the robot starts from (neutral when not given).
    Eigen::VectorXd home_posture;

    /// Throws orca::Error listing every problem found.
    static ControllerConfiguration fromFile(const std::string& path);
    static ControllerConfiguration fromString(const std::string& yaml);
    /// Builds from the `robot` and `controller` keys of `root`, recording
    /// problems in its document instead of throwing (for documents that hold
    /// more than a controller, such as simulation scenarios).
    static ControllerConfiguration fromNode(const ConfigurationNode& root);
    /// Every problem of a configuration file, empty when it is valid.
    static std::vector<std::string> check(const std::string& path);
};

} // namespace orca::common
