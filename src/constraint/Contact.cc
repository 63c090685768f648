#include <orca/common/Error.h>
#include <orca/constraint/Contact.h>
#include <orca/robot/RobotModel.h>

#include <limits>

namespace orca::constraint {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kExistenceRows = 6;
constexpr int kCopRows = 4;
} // namespace

Contact::Contact(std::string name)
    : FrictionContact(std::move(name), kExistenceRows, kCopRows)
    , x_min_(-kInf)
    , x_max_(kInf)
    , y_min_(-kInf)
    , y_max_(kInf)
{
}

void Contact::setContactRectangle(double x_min, double x_max, double y_min, double y_max)
{
    if (!(x_min <= 0.0 && 0.0 <= x_max && y_min <= 0.0 && 0.0 <= y_max))
        throw Error("Contact '" + getName() + "': the rectangle must contain the frame origin "
                    "(x_min <= 0 <= x_max, y_min <= 0 <= y_max)");
    x_min_ = x_min, x_max_ = x_max, y_min_ = y_min, y_max_ = y_max;
}

void Contact::updateKindRows()
{
    auto& C = constraintFunction().C();
    auto& lb = constraintFunction().lowerBound();
    auto& ub = constraintFunction().upperBound();
    const int nv = robot().getGeneralizedVelocitySize();
    // Centre of pressure, in the sole frame R: [a_f ; a_tau] . [R' f ; R' tau] <= 0.
    const Eigen::Matrix3d R = robot().getTransform(frameIndex()).topLeftCorner<3, 3>();
    int row = kindRow();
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
