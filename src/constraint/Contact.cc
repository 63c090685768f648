#include <orca/common/Error.h>
#include <orca/constraint/Contact.h>
#include <orca/robot/RobotModel.h>

#include <limits>

namespace orca::constraint {

using optim::ControlVariable;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kExistenceRows = 6;
constexpr int kCopRows = 4;
} // namespace

Contact::Contact(std::string name)
    : GenericConstraint(name, ControlVariable::Composite)
    , existence_(name + "_existence")
    , friction_(name + "_friction")
    , x_min_(-kInf)
    , x_max_(kInf)
    , y_min_(-kInf)
    , y_max_(kInf)
{
    setCompositeVariables({ControlVariable::GeneralisedAcceleration, ControlVariable::ExternalWrench});
}

void Contact::setContactFrame(const std::string& frame)
{
    existence_.setContactFrame(frame);
    friction_.setContactFrame(frame);
}

void Contact::setNumberOfFaces(int faces)
{
    friction_.setNumberOfFaces(faces);
    if (hasRobotModel() && !getSegments().empty())
        resize();
}

void Contact::setContactRectangle(double x_min, double x_max, double y_min, double y_max)
{
    if (!(x_min <= 0.0 && 0.0 <= x_max && y_min <= 0.0 && 0.0 <= y_max))
        throw Error("Contact '" + getName() + "': the rectangle must contain the frame origin "
                    "(x_min <= 0 <= x_max, y_min <= 0 <= y_max)");
    x_min_ = x_min, x_max_ = x_max, y_min_ = y_min, y_max_ = y_max;
}

void Contact::onResize()
{
    existence_.setRobotModel(getRobotModel());
    friction_.setRobotModel(getRobotModel());
    if (!getContactFrame().empty())
        setContactFrame(getContactFrame());
    const int rows = kExistenceRows + friction_.getNumberOfRows() + kCopRows;
    constraintFunction().resize(rows, getVariableSize());
    // resize zeroes C: the existence rows' wrench part and the wrench rows'
    // acceleration part stay so, the other blocks are written each cycle.
}

void Contact::onActivation()
{
    if (getContactFrame().empty())
        throw Error("Contact '" + getName() + "' has no frame: call setContactFrame(frame) before activating");
    existence_.resolveFrame();
    friction_.resolveFrame();
    wrench_.setZero();
}

void Contact::onUpdateConstraintFunction(double, double)
{
    auto& C = constraintFunction().C();
    auto& lb = constraintFunction().lowerBound();
    auto& ub = constraintFunction().upperBound();
    const int nv = robot().getGeneralizedVelocitySize();
    const int friction_rows = friction_.getNumberOfRows();
    existence_.computeRows(C.topLeftCorner(kExistenceRows, nv), lb.head(kExistenceRows), ub.head(kExistenceRows));
    friction_.computeRows(C.block(kExistenceRows, nv, friction_rows, 6), lb.segment(kExistenceRows, friction_rows),
                          ub.segment(kExistenceRows, friction_rows), getRampFactor());

    // Centre of pressure, in the sole frame R: [a_f ; a_tau] . [R' f ; R' tau] <= 0.
    const Eigen::Matrix3d R = robot().getTransform(existence_.getContactFrameIndex()).topLeftCorner<3, 3>();
    int row = kExistenceRows + friction_rows;
    const auto cop_row = [&](const Eigen::Vector3d& a_f, const Eigen::Vector3d& a_tau, double bound) {
        C.block<1, 3>(row, nv) = (R * a_f).transpose();
        C.block<1, 3>(row, nv + 3) = (R * a_tau).transpose();
        lb[row] = -kInf;
        ub[row] = 0.0;
        if (!std::isfinite(bound)) { // an open side
            C.row(row).setZero();
            ub[row] = kInf;
        }
        ++row;
    };
    cop_row(Eigen::Vector3d(0, 0, -x_max_), Eigen::Vector3d(0, -1, 0), x_max_);
    cop_row(Eigen::Vector3d(0, 0, x_min_), Eigen::Vector3d(0, 1, 0), x_min_);
    cop_row(Eigen::Vector3d(0, 0, -y_max_), Eigen::Vector3d(1, 0, 0), y_max_);
    cop_row(Eigen::Vector3d(0, 0, y_min_), Eigen::Vector3d(-1, 0, 0), y_min_);
}

} // namespace orca::constraint
