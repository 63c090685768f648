#include <orca/common/Error.h>
#include <orca/constraint/CollisionAvoidanceConstraint.h>
#include <orca/robot/RobotModel.h>

#include "collision/CollisionScene.h"
#include "collision/RobotGeometry.h"

#include <cmath>

namespace orca::constraint {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// The lower bound of a row no pair takes: 0 >= -1.
constexpr double kOpenRowBound = -1.0;
// The time step (s) of the central differences that give d_ddot's part at
// constant twists.
constexpr double kTwistStep = 1e-4;
// The period assumed before the controller has given a valid one.
constexpr double kDefaultPeriod = 1e-3;
} // namespace

CollisionAvoidanceConstraint::CollisionAvoidanceConstraint(std::string name)
    : GenericConstraint(std::move(name), optim::ControlVariable::GeneralisedAcceleration),
      scene_(std::make_unique<collision::CollisionScene>())
{
}

CollisionAvoidanceConstraint::~CollisionAvoidanceConstraint() = default;

void CollisionAvoidanceConstraint::setMinimumDistance(double distance)
{
    if (!(distance >= 0.0 && distance < influence_distance_))
        throw Error("'" + getName() + "': minimum distance " + std::to_string(distance) +
                    " m, expected >= 0 and below the influence distance (" + std::to_string(influence_distance_) +
                    " m)");
    minimum_distance_ = distance;
}

void CollisionAvoidanceConstraint::setInfluenceDistance(double distance)
{
    if (!(distance > minimum_distance_ && std::isfinite(distance)))
        throw Error("'" + getName() + "': influence distance " + std::to_string(distance) +
                    " m, expected finite and above the minimum distance (" + std::to_string(minimum_distance_) +
                    " m)");
    influence_distance_ = distance;
}

void CollisionAvoidanceConstraint::setDamping(double damping)
{
    if (!(damping > 0.0 && std::isfinite(damping)))
        throw Error("'" + getName() + "': damping " + std::to_string(damping) + " m/s, expected finite and > 0");
    damping_ = damping;
}

void CollisionAvoidanceConstraint::setMaximumRows(int rows)
{
    if (rows < 1)
        throw Error("'" + getName() + "': maximum rows " + std::to_string(rows) + ", expected >= 1");
    maximum_rows_ = rows;
    if (hasRobotModel())
        resize();
}

collision::CollisionScene& CollisionAvoidanceConstraint::scene() { return *scene_; }
const collision::CollisionScene& CollisionAvoidanceConstraint::scene() const { return *scene_; }

int CollisionAvoidanceConstraint::getNumberOfPairs() const { return scene_->pairCount(); }
int CollisionAvoidanceConstraint::getNumberOfShapes() const { return static_cast<int>(scene_->bodies().size()); }

const std::string& CollisionAvoidanceConstraint::getShapeName(int shape) const
{
    if (shape < 0 || shape >= getNumberOfShapes())
        throw Error("'" + getName() + "': shape " + std::to_string(shape) + ", expected 0 to " +
                    std::to_string(getNumberOfShapes() - 1));
    return scene_->bodies()[shape].name;
}

const std::string& CollisionAvoidanceConstraint::getShapeFrame(int shape) const
{
    getShapeName(shape); // checks the index
    return scene_->bodies()[shape].frame_name;
}

std::vector<std::pair<std::string, std::string>> CollisionAvoidanceConstraint::getPairNames() const
{
    std::vector<std::pair<std::string, std::string>> names;
    for (int k = 0; k < scene_->pairCount(); ++k)
        names.emplace_back(scene_->bodies()[scene_->pair(k).first()].name,
                           scene_->bodies()[scene_->pair(k).second()].name);
    return names;
}

void CollisionAvoidanceConstraint::rebuildScene()
{
    if (!hasRobotModel())
        return;
    // Built aside, so that a setting refused leaves the scene as it was.
    auto scene = std::make_unique<collision::CollisionScene>();
    buildScene(*scene);
    scene->reserve(maximum_rows_);
    scene_ = std::move(scene);
    scene_robot_ = &robot();
}

collision::RobotGeometry& CollisionAvoidanceConstraint::robotGeometry()
{
    if (geometry_robot_ != &robot()) {
        geometry_ = std::make_unique<collision::RobotGeometry>(robot());
        geometry_robot_ = &robot();
    }
    geometry_->restorePairs();
    return *geometry_;
}

void CollisionAvoidanceConstraint::onResize()
{
    if (scene_robot_ != &robot())
        rebuildScene();
    const int nv = robot().getGeneralizedVelocitySize();
    jacobian_a_.setZero(6, nv);
    jacobian_b_.setZero(6, nv);
    bounded_.reserve(maximum_rows_);
    scene_->reserve(maximum_rows_);
    constraintFunction().resize(maximum_rows_, getVariableSize());
}

void CollisionAvoidanceConstraint::onUpdateConstraintFunction(double, double dt)
{
    if (!(dt > 0.0))
        dt = kDefaultPeriod;
    // The rows no pair takes read 0 >= -1: always held, and present every
    // cycle, so that the solvers' set-ups (which depend on the sides of the
    // rows that are bounded) never change.
    auto& f = constraintFunction();
    f.C().setZero();
    f.lowerBound().setConstant(kOpenRowBound);
    f.upperBound().setConstant(kInf);
    scene_->update(robot(), influence_distance_, maximum_rows_, exact_acceleration_);
    smallest_distance_ = scene_->smallestDistance();

    bounded_.clear();
    auto& entry_damping = scene_->entryDamping();
    const double span = influence_distance_ - minimum_distance_;
    for (const int k : scene_->closest()) {
        const auto& query = scene_->pair(k);
        BoundedPair pair;
        pair.first = query.first();
        pair.second = query.second();
        pair.distance = query.distance();
        pair.first_point = query.firstPoint();
        pair.second_point = query.secondPoint();
        pair.normal = query.normal();
        const int row = static_cast<int>(bounded_.size());
        differentiate(k, row, pair);
        // The damping that admits the pair's approach speed where it entered.
        const double depth = (pair.distance - minimum_distance_) / span;
        if (entry_damping[k] == 0.0)
            entry_damping[k] = depth > 0.0 ? std::max(damping_, -pair.rate / depth) : damping_;
        const double allowed_rate = -entry_damping[k] * depth;
        f.lowerBound()[row] = (allowed_rate - pair.rate) / dt - pair.bias_acceleration;
        bounded_.push_back(pair);
    }
}

void CollisionAvoidanceConstraint::differentiate(int k, int row, BoundedPair& pair)
{
    auto C = constraintFunction().C().row(row);
    pair.rate = 0.0;
    pair.bias_acceleration = 0.0;
    // Each witness point held to its body: its velocity v, its body's
    // angular velocity w and its acceleration a = J dnu + bias. Exact: a - w
    // x v is what the body's acceleration adds to the motion it would have
    // at a constant twist, whose own part of d_ddot the pair gives.
    const auto addPoint = [&](const collision::CollisionBody& body, const Eigen::Vector3d& point,
                              Eigen::MatrixXd& jacobian, double sign) {
        if (!body.onRobot()) { // a world body moves by its own, constant, velocity
            const Eigen::Vector3d from_origin = point - body.world_pose.getTranslation();
            const Eigen::Vector3d velocity =
                body.world_velocity.head<3>() + body.world_velocity.tail<3>().cross(from_origin);
            pair.rate += sign * pair.normal.dot(velocity);
            return;
        }
        const Eigen::Matrix4d world_H_frame = robot().getTransform(body.frame);
        const Eigen::Vector3d local =
            world_H_frame.topLeftCorner<3, 3>().transpose() * (point - world_H_frame.topRightCorner<3, 1>());
        robot().getPointFreeFloatingJacobian(body.frame, local, jacobian);
        const auto& nu = robot().getGeneralizedVelocity();
        const Eigen::Vector3d velocity = jacobian.topRows<3>() * nu, angular = jacobian.bottomRows<3>() * nu;
        C.noalias() += sign * pair.normal.transpose() * jacobian.topRows<3>();
        const Eigen::Vector3d bias = robot().getPointBiasAcc(body.frame, local).head<3>();
        pair.bias_acceleration +=
            sign * pair.normal.dot(exact_acceleration_ ? Eigen::Vector3d(bias - angular.cross(velocity)) : bias);
    };
    const auto& bodies = scene_->bodies();
    addPoint(bodies[pair.first], pair.first_point, jacobian_a_, -1.0);
    addPoint(bodies[pair.second], pair.second_point, jacobian_b_, 1.0);
    pair.rate += C.dot(robot().getGeneralizedVelocity());
    if (exact_acceleration_)
        pair.bias_acceleration += scene_->pair(k).secondDerivativeUnderTwists(bodies[pair.first],
                                                                             bodies[pair.second], kTwistStep);
}

} // namespace orca::constraint
