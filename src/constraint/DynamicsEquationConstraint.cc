#include <orca/constraint/DynamicsEquationConstraint.h>
#include <orca/robot/RobotModel.h>

namespace orca::constraint {

using optim::ControlVariable;

DynamicsEquationConstraint::DynamicsEquationConstraint(std::string name)
    : GenericConstraint(std::move(name), ControlVariable::X)
{
}

void DynamicsEquationConstraint::loadRobotModel(const std::string& urdf_url, robot::BaseType base)
{
    auto robot = std::make_shared<robot::RobotModel>();
    robot->loadModelFromFile(urdf_url, base);
    setRobotModel(robot);
    setControlVariableMapping(std::make_shared<optim::ControlVariableMapping>(
        robot->getNrOfDegreesOfFreedom(), robot->isFloatingBase()));
    resize();
}

void DynamicsEquationConstraint::setGravity(const Eigen::Vector3d& gravity)
{
    robot().setGravity(gravity);
}

void DynamicsEquationConstraint::setExternalWrenchOwners(std::vector<const common::TaskBase*> owners)
{
    owners_ = std::move(owners);
}

optim::DeterminedColumns DynamicsEquationConstraint::determinedColumns() const
{
    const auto& layout = mapping();
    return {layout.getSize(ControlVariable::FloatingBaseWrench), layout.getSegment(ControlVariable::JointTorque)};
}

void DynamicsEquationConstraint::onResize()
{
    const auto& layout = mapping();
    const int nv = robot().getGeneralizedVelocitySize();
    constraintFunction().resize(nv, getVariableSize());
    // S_tau is constant: the joint torques enter their own rows, the floating
    // base (not actuated) has zero columns.
    const auto floating_base_wrench = layout.getSegment(ControlVariable::FloatingBaseWrench);
    const auto joint_torque = layout.getSegment(ControlVariable::JointTorque);
    constraintFunction().C().block(floating_base_wrench.size, joint_torque.start, joint_torque.size, joint_torque.size)
        .setIdentity();
    // Without owners (standalone use) the wrenches act at the layout's frames.
    wrench_frames_.clear();
    if (owners_.empty())
        for (const auto& frame : layout.getExternalWrenchFrames())
            wrench_frames_.push_back(robot().getFrameIndex(frame));
    wrench_jacobian_.setZero(6, nv);
}

void DynamicsEquationConstraint::onUpdateConstraintFunction(double, double)
{
    const auto& layout = mapping();
    auto& C = constraintFunction().C();
    const auto acceleration = layout.getSegment(ControlVariable::GeneralisedAcceleration);
    C.middleCols(acceleration.start, acceleration.size) = -robot().getMassMatrix();
    for (int i = 0; i < layout.getNumberOfExternalWrenches(); ++i) {
        const auto wrench = layout.getSegment(ControlVariable::ExternalWrench, i);
        const bool owned = !owners_.empty();
        const int frame = owned ? owners_[i]->getExternalWrenchFrameIndex() : wrench_frames_[i];
        if (frame < 0 || (owned && !owners_[i]->isActive())) {
            C.middleCols(wrench.start, wrench.size).setZero(); // an inactive contact exerts nothing
            continue;
        }
        robot().getPointFreeFloatingJacobian(frame, owned ? owners_[i]->getExternalWrenchPoint() : Eigen::Vector3d::Zero(),
                                             wrench_jacobian_);
        C.middleCols(wrench.start, wrench.size) = wrench_jacobian_.transpose();
        // A force-only wrench leaves its torque's columns to its owner's rows
        // alone, which give them outright (tau = 0).
        if (owned && !owners_[i]->transmitsTorque())
            C.middleCols(wrench.start + 3, 3).setZero();
    }
    constraintFunction().lowerBound() = robot().getGeneralizedBiasForces();
    constraintFunction().upperBound() = constraintFunction().lowerBound();
}

} // namespace orca::constraint
