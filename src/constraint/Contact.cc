#include <orca/common/ConfigurationNode.h>
#include <orca/common/Error.h>
#include <orca/constraint/Contact.h>
#include <orca/robot/RobotModel.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace orca::constraint {

using optim::ControlVariable;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kExistenceRows = 6;
constexpr int kCopRows = 4;
constexpr double kPi = 3.14159265358979323846;
} // namespace

Contact::Contact(std::string name)
    : GenericConstraint(std::move(name), ControlVariable::Composite)
    , x_min_(-kInf)
    , x_max_(kInf)
    , y_min_(-kInf)
    , y_max_(kInf)
    , f_max_(kInf)
{
    setCompositeVariables({ControlVariable::GeneralisedAcceleration, ControlVariable::ExternalWrench});
}

void Contact::setContactFrame(const std::string& frame)
{
    const int index = hasRobotModel() ? robot().getFrameIndex(frame) : -1;
    frame_ = frame;
    frame_index_ = index;
}

void Contact::setFrictionCoeff(double mu)
{
    if (!(mu > 0.0) || !std::isfinite(mu))
        throw Error("Contact '" + getName() + "': friction coefficient " + std::to_string(mu) + ", expected > 0");
    mu_ = mu;
}

void Contact::setNumberOfFaces(int faces)
{
    if (faces < 3)
        throw Error("Contact '" + getName() + "': " + std::to_string(faces) + " faces, expected at least 3");
    faces_ = faces;
    if (hasRobotModel())
        resize();
}

void Contact::setMargin(double margin)
{
    if (!(margin >= 0.0) || !std::isfinite(margin))
        throw Error("Contact '" + getName() + "': margin " + std::to_string(margin) + ", expected >= 0");
    margin_ = margin;
}

void Contact::setConeOrientation(const Eigen::Matrix3d& rotation)
{
    if (!rotation.allFinite() || (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
        rotation.determinant() < 0.0)
        throw Error("Contact '" + getName() + "': the cone orientation must be a rotation matrix");
    cone_orientation_ = rotation;
}

void Contact::setContactRectangle(double x_min, double x_max, double y_min, double y_max)
{
    if (!(x_min <= 0.0 && 0.0 <= x_max && y_min <= 0.0 && 0.0 <= y_max))
        throw Error("Contact '" + getName() + "': the rectangle must contain the frame origin "
                    "(x_min <= 0 <= x_max, y_min <= 0 <= y_max)");
    x_min_ = x_min, x_max_ = x_max, y_min_ = y_min, y_max_ = y_max;
}

void Contact::setNormalForceLimits(double f_min, double f_max)
{
    if (!(f_min >= 0.0 && f_min <= f_max))
        throw Error("Contact '" + getName() + "': normal force limits [" + std::to_string(f_min) + ", " +
                    std::to_string(f_max) + "], expected 0 <= f_min <= f_max");
    f_min_ = f_min;
    f_max_ = f_max;
}

void Contact::setExistenceDamping(double kd)
{
    if (!(kd >= 0.0) || !std::isfinite(kd))
        throw Error("Contact '" + getName() + "': existence damping " + std::to_string(kd) + ", expected >= 0");
    kd_ = kd;
}

void Contact::configure(const common::ConfigurationNode& node)
{
    GenericConstraint::configure(node);
    const std::string frame = node.getString("contact_frame");
    if (!frame.empty())
        node.guard("contact_frame", [&] { setContactFrame(frame); });
    const auto scalar = [&](const char* key, auto set) {
        if (node.has(key)) {
            const double value = node.getDouble(key, 0.0);
            node.guard(key, [&] { set(value); });
        }
    };
    scalar("friction_coeff", [&](double v) { setFrictionCoeff(v); });
    scalar("margin", [&](double v) { setMargin(v); });
    scalar("existence_damping", [&](double v) { setExistenceDamping(v); });
    if (node.has("number_of_faces")) {
        const int faces = node.getInt("number_of_faces", faces_);
        node.guard("number_of_faces", [&] { setNumberOfFaces(faces); });
    }
    if (node.has("contact_rectangle")) {
        const Eigen::VectorXd r = node.getVector("contact_rectangle", 4);
        node.guard("contact_rectangle", [&] { setContactRectangle(r[0], r[1], r[2], r[3]); });
    }
    if (node.has("normal_force_limits")) {
        const Eigen::VectorXd f = node.getVector("normal_force_limits", 2);
        node.guard("normal_force_limits", [&] { setNormalForceLimits(f[0], f[1]); });
    }
}

void Contact::onResize()
{
    if (!frame_.empty())
        frame_index_ = robot().getFrameIndex(frame_);
    const int nv = robot().getGeneralisedVelocitySize();
    constraintFunction().resize(kExistenceRows + faces_ + kCopRows + 1, getVariableSize());
    J_.setZero(6, nv);
}

void Contact::onActivation()
{
    if (frame_.empty())
        throw Error("Contact '" + getName() + "' has no frame: call setContactFrame(frame) before activating");
    frame_index_ = robot().getFrameIndex(frame_);
    wrench_.setZero();
}

void Contact::onUpdateConstraintFunction(double, double)
{
    auto& C = constraintFunction().C();
    auto& lb = constraintFunction().lowerBound();
    auto& ub = constraintFunction().upperBound();
    const int nv = robot().getGeneralisedVelocitySize();
    C.setZero();

    // Existence: the contact frame does not accelerate.
    robot().getFrameFreeFloatingJacobian(frame_index_, J_);
    C.topLeftCorner(kExistenceRows, nv) = J_;
    lb.head<kExistenceRows>() = -robot().getFrameBiasAcc(frame_index_) - kd_ * (J_ * robot().getGeneralisedVelocity());
    ub.head<kExistenceRows>() = lb.head<kExistenceRows>();

    // The wrench rows act on w = [f; tau] in world axes: rotate into the
    // sole frame R and the cone frame R * cone_orientation.
    const Eigen::Matrix3d R = robot().getTransform(frame_index_).topLeftCorner<3, 3>();
    const Eigen::Matrix3d cone = R * cone_orientation_;
    const Eigen::Vector3d normal = cone.col(2);
    int row = kExistenceRows;
    const double mu = (mu_ - margin_) * std::cos(kPi / faces_);
    for (int k = 0; k < faces_; ++k, ++row) {
        const double angle = 2.0 * kPi * k / faces_;
        const Eigen::Vector3d tangent = cone * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
        C.block<1, 3>(row, nv) = (tangent - mu * normal).transpose();
        lb[row] = -kInf;
        ub[row] = 0.0;
    }
    // Centre of pressure, in the sole frame: [a_f ; a_tau] . [R' f ; R' tau] <= 0.
    const auto cop_row = [&](const Eigen::Vector3d& a_f, const Eigen::Vector3d& a_tau, double bound) {
        C.block<1, 3>(row, nv) = (R * a_f).transpose();
        C.block<1, 3>(row, nv + 3) = (R * a_tau).transpose();
        lb[row] = -kInf;
        ub[row] = std::isfinite(bound) ? 0.0 : kInf;
        ++row;
    };
    cop_row(Eigen::Vector3d(0, 0, -x_max_), Eigen::Vector3d(0, -1, 0), x_max_);
    cop_row(Eigen::Vector3d(0, 0, x_min_), Eigen::Vector3d(0, 1, 0), x_min_);
    cop_row(Eigen::Vector3d(0, 0, -y_max_), Eigen::Vector3d(1, 0, 0), y_max_);
    cop_row(Eigen::Vector3d(0, 0, y_min_), Eigen::Vector3d(-1, 0, 0), y_min_);
    // Guard the products above with an infinite coefficient: such a side is open.
    for (int r = row - kCopRows; r < row; ++r)
        if (!C.row(r).allFinite())
            C.row(r).setZero();

    // Normal force, ramped with the lifecycle.
    const double weight = robot().getTotalMass() * robot().getGravity().norm();
    const double ramp = getRampFactor();
    C.block<1, 3>(row, nv) = normal.transpose();
    lb[row] = ramp * f_min_;
    ub[row] = ramp * (std::isfinite(f_max_) ? f_max_ : (ramp < 1.0 ? 2.0 * weight : kInf));
}

} // namespace orca::constraint
