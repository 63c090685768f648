#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/JointTorqueTask.h>

namespace orca::task {

JointTorqueTask::JointTorqueTask(std::string name)
    : GenericTask(std::move(name), optim::ControlVariable::JointTorque)
{
}

void JointTorqueTask::setDesired(const Eigen::VectorXd& torque)
{
    if (hasRobotModel() && torque.size() != robot().getNrOfDegreesOfFreedom())
        throw Error("JointTorqueTask '" + getName() + "': desired torque has size " + std::to_string(torque.size()) +
                    ", expected " + std::to_string(robot().getNrOfDegreesOfFreedom()));
    if (!torque.allFinite())
        throw Error("JointTorqueTask '" + getName() + "': the desired torque must be finite");
    torque_des_ = torque;
}

void JointTorqueTask::onResize()
{
    const int ndof = robot().getNrOfDegreesOfFreedom();
    if (torque_des_.size() != ndof)
        torque_des_.setZero(ndof);
    euclidianNorm().setIdentity(getVariableSize());
}

void JointTorqueTask::onUpdateAffineFunction(double, double)
{
    euclidianNorm().f() = -torque_des_;
}

} // namespace orca::task
