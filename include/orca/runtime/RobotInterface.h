#pragma once

namespace orca::robot {
class RobotModel;
}
namespace orca::optim {
class Controller;
}

namespace orca::runtime {

/// A robot as the real-time loop sees it, implemented by the user for their
/// robot (a driver's API, a fieldbus) or by SimulatedRobot. Both calls run
/// inside the loop: they must not block beyond the robot's own I/O, allocate
/// or print.
class RobotInterface {
public:
    virtual ~RobotInterface() = default;
    /// Reads the measured state into the model (RobotModel::setRobotState).
    /// False when no state could be read: the cycle counts as failed, the
    /// controller is not updated and its last command is sent again.
    virtual bool readState(robot::RobotModel& robot) = 0;
    /// Sends the controller's command of this cycle, in its CommandMode
    /// (getJointTorqueCommand, getJointPositionCommand, ...).
    virtual void writeCommand(const optim::Controller& controller) = 0;
};

} // namespace orca::runtime
