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

std::vector<TypeDescription::Key> pidControllerKeys(const std::string& prefix, const std::string& axes)
{
    const std::string per_axis = "one number for " + axes + " or one per axis";
    return {
        {prefix + "kp", "100.0", "0", "proportional gain (" + per_axis + ")"},
        {prefix + "kd", "20.0", "0", "derivative gain (" + per_axis + ")"},
        {prefix + "ki", "0.0", "0", "integral gain (" + per_axis + ")"},
        {prefix + "windup_limit", "1.0", "none", "bound on the integral term's magnitude (" + per_axis + ")"},
    };
}

std::vector<TypeDescription::Key> cartesianAccelerationPIDKeys()
{
    const std::vector<TypeDescription::Key> frames_and_pose{
        {"servo.control_frame", "arm_left_7_link", "required", "the frame whose pose is servoed"},
        {"servo.base_frame", "torso_2_link", "the world",
         "the frame the desired pose is given in (a moving base frame moves the target with it)"},
        {"servo.desired_pose", "{position: [0.4, 0.3, 0.9], orientation: [1.0, 0.0, 0.0, 0.0]}",
         "the pose at activation",
         "the target pose in the base frame: position [x, y, z] (m), orientation [qw, qx, qy, qz]"},
    };
    return joinKeys({frames_and_pose, pidControllerKeys("servo.", "the six axes [x y z rx ry rz]")});
}

} // namespace orca::common
