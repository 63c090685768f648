#include <orca/common/Error.h>
#include <orca/constraint/LinearizedCoulombConstraint.h>
#include <orca/robot/RobotModel.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace orca::constraint {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
} // namespace

LinearizedCoulombConstraint::LinearizedCoulombConstraint(std::string name)
    : GenericConstraint(std::move(name), optim::ControlVariable::ExternalWrench)
    , f_max_(kInf)
{
}

void LinearizedCoulombConstraint::setContactFrame(const std::string& frame)
{
    const int index = hasRobotModel() ? robot().getFrameIndex(frame) : -1;
    frame_ = frame;
    frame_index_ = index;
}

void LinearizedCoulombConstraint::setFrictionCoeff(double mu)
{
    if (!(mu > 0.0) || !std::isfinite(mu))
        throw Error("'" + getName() + "': friction coefficient " + std::to_string(mu) + ", expected > 0");
    mu_ = mu;
}

void LinearizedCoulombConstraint::setNumberOfFaces(int faces)
{
    if (faces < 3)
        throw Error("'" + getName() + "': " + std::to_string(faces) + " faces, expected at least 3");
    faces_ = faces;
    if (hasRobotModel() && !getSegments().empty())
        resize();
}

void LinearizedCoulombConstraint::setMargin(double margin)
{
    if (!(margin >= 0.0) || !std::isfinite(margin))
        throw Error("'" + getName() + "': margin " + std::to_string(margin) + ", expected >= 0");
    margin_ = margin;
}

void LinearizedCoulombConstraint::setConeOrientation(const Eigen::Matrix3d& rotation)
{
    if (!rotation.allFinite() || (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
        rotation.determinant() < 0.0)
        throw Error("'" + getName() + "': the cone orientation must be a rotation matrix");
    cone_orientation_ = rotation;
}

void LinearizedCoulombConstraint::setNormalForceLimits(double f_min, double f_max)
{
    if (!(f_min >= 0.0 && f_min <= f_max))
        throw Error("'" + getName() + "': normal force limits [" + std::to_string(f_min) + ", " +
                    std::to_string(f_max) + "], expected 0 <= f_min <= f_max");
    f_min_ = f_min;
    f_max_ = f_max;
}

void LinearizedCoulombConstraint::resolveFrame()
{
    if (frame_.empty())
        throw Error("'" + getName() + "' has no frame: call setContactFrame(frame) before activating");
    frame_index_ = robot().getFrameIndex(frame_);
}

void LinearizedCoulombConstraint::onResize()
{
    if (!frame_.empty())
        frame_index_ = robot().getFrameIndex(frame_);
    constraintFunction().resize(getNumberOfRows(), getVariableSize());
}

void LinearizedCoulombConstraint::onActivation()
{
    resolveFrame();
}

void LinearizedCoulombConstraint::computeRows(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> lb,
                                              Eigen::Ref<Eigen::VectorXd> ub, double force_scale) const
{
    const Eigen::Matrix3d cone = cone_axes_ == ConeAxes::World
                                     ? cone_orientation_
                                     : Eigen::Matrix3d(robot().getTransform(frame_index_).topLeftCorner<3, 3>() *
                                                       cone_orientation_);
    const Eigen::Vector3d normal = cone.col(2);
    const double mu = (mu_ - margin_) * std::cos(kPi / faces_);
    C.setZero();
    for (int k = 0; k < faces_; ++k) {
        const double angle = 2.0 * kPi * k / faces_;
        const Eigen::Vector3d tangent = cone * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
        C.block<1, 3>(k, 0) = (tangent - mu * normal).transpose();
        lb[k] = -kInf;
        ub[k] = 0.0;
    }
    // While a contact ramps, an open f_max becomes finite so that the
    // contact's share of the weight rises or falls continuously.
    const double weight = robot().getTotalMass() * robot().getGravity().norm();
    const double f_max = std::isfinite(f_max_) ? f_max_ : (force_scale < 1.0 ? 2.0 * weight : kInf);
    C.block<1, 3>(faces_, 0) = normal.transpose();
    lb[faces_] = force_scale * f_min_;
    ub[faces_] = force_scale * f_max;
}

void LinearizedCoulombConstraint::onUpdateConstraintFunction(double, double)
{
    computeRows(constraintFunction().C(), constraintFunction().lowerBound(), constraintFunction().upperBound(),
                getRampFactor());
}

} // namespace orca::constraint
