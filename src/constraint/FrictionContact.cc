#include <orca/common/Error.h>
#include <orca/constraint/FrictionContact.h>
#include <orca/robot/RobotModel.h>

namespace orca::constraint {

using optim::ControlVariable;

FrictionContact::FrictionContact(std::string name, int existence_rows, int kind_rows)
    : GenericConstraint(name, ControlVariable::Composite)
    , existence_(name + "_existence")
    , friction_(name + "_friction")
    , existence_rows_(existence_rows)
    , kind_rows_(kind_rows)
{
    setCompositeVariables({ControlVariable::GeneralisedAcceleration, ControlVariable::ExternalWrench});
}

void FrictionContact::setContactFrame(const std::string& frame)
{
    existence_.setContactFrame(frame);
    friction_.setContactFrame(frame);
}

void FrictionContact::setNumberOfFaces(int faces)
{
    friction_.setNumberOfFaces(faces);
    if (hasRobotModel() && !getSegments().empty())
        resize();
}

void FrictionContact::onResize()
{
    existence_.setRobotModel(getRobotModel());
    friction_.setRobotModel(getRobotModel());
    if (!getContactFrame().empty())
        setContactFrame(getContactFrame());
    constraintFunction().resize(kindRow() + kind_rows_, getVariableSize());
    // resize zeroes C: the existence rows' wrench part and the wrench rows'
    // acceleration part stay so, the other blocks are written each cycle.
    onResizeKindRows();
}

void FrictionContact::onActivation()
{
    if (getContactFrame().empty())
        throw Error("'" + getName() + "' has no frame: call setContactFrame(frame) before activating");
    existence_.resolveFrame();
    friction_.resolveFrame();
    wrench_.setZero();
}

Eigen::Vector3d FrictionContact::getContactPosition() const
{
    return robot().getPointPosition(frameIndex(), getExternalWrenchPoint());
}

void FrictionContact::onUpdateConstraintFunction(double, double)
{
    auto& C = constraintFunction().C();
    auto& lb = constraintFunction().lowerBound();
    auto& ub = constraintFunction().upperBound();
    const int nv = robot().getGeneralizedVelocitySize();
    const int friction_rows = friction_.getNumberOfRows();
    existence_.computeRows(C.topLeftCorner(existence_rows_, nv), lb.head(existence_rows_), ub.head(existence_rows_),
                           getExternalWrenchPoint());
    friction_.computeRows(C.block(existence_rows_, nv, friction_rows, 6), lb.segment(existence_rows_, friction_rows),
                          ub.segment(existence_rows_, friction_rows), getRampFactor());
    updateKindRows();
}

} // namespace orca::constraint
