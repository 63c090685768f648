#include <orca/configuration/ConfigurationNode.h>
#include <orca/robot/RobotModel.h>
#include <orca/servo/CartesianAccelerationPID.h>
#include <orca/servo/PIDController.h>

#include "configuration/Loaders.h"

namespace orca::common {

void loadPIDController(PIDController& pid, const ConfigurationNode& node)
{
    using Setter = void (PIDController::*)(const Eigen::VectorXd&);
    const auto read = [&](const char* key, const Eigen::VectorXd& current, Setter set) {
        if (!node.has(key))
            return;
        const Eigen::VectorXd value = node.getVector(key, pid.size() > 0 ? pid.size() : -1, true, current);
        node.guard(key, [&] { (pid.*set)(value); });
    };
    read("kp", pid.getProportionalGain(), &PIDController::setProportionalGain);
    read("kd", pid.getDerivativeGain(), &PIDController::setDerivativeGain);
    read("ki", pid.getIntegralGain(), &PIDController::setIntegralGain);
    read("windup_limit", pid.getWindupLimit(), &PIDController::setWindupLimit);
}

void loadCartesianAccelerationPID(CartesianAccelerationPID& servo, const ConfigurationNode& node)
{
    using Setter = void (CartesianAccelerationPID::*)(const std::string&);
    const auto& robot = servo.getRobotModel();
    const auto readFrame = [&](const char* key, bool required, Setter set) {
        if (!required && !node.has(key))
            return;
        const std::string frame = node.getString(key);
        if (frame.empty())
            return;
        if (robot && !robot->hasFrame(frame)) {
            node.guard(key, [&] { robot->getFrameIndex(frame); }); // its message lists the frames
            return;
        }
        (servo.*set)(frame);
    };
    readFrame("control_frame", true, &CartesianAccelerationPID::setControlFrame);
    readFrame("base_frame", false, &CartesianAccelerationPID::setBaseFrame);
    loadPIDController(*servo.pid(), node);
    if (node.has("desired_pose"))
        servo.setDesiredPose(node.getPose("desired_pose"));
}

} // namespace orca::common
