// Collision avoidance: the distances of SelfCollisionConstraint and
// ObstacleAvoidanceConstraint against Coal's distance between the shapes
// placed by Pinocchio's own kinematics, their rates and second derivatives
// against finite differences of that distance along a motion, the rows a
// pair does or does not add, and the constraint keeping a Panda's hand off a
// sphere a Cartesian task drives it into, on every backend.
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/geometry.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/geometry.hpp>
#include <pinocchio/parsers/srdf.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <coal/BVH/BVH_model.h>
#include <coal/distance.h>
#include <coal/mesh_loader/loader.h>
#include <coal/shape/geometric_shapes.h>

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

using namespace orca;

namespace {

/// The robot's collision geometries placed by Pinocchio's forward
/// kinematics (each mesh as the convex hull Coal builds), and Coal's
/// distance between two of them or one of them and a sphere.
struct ReferenceGeometry {
    pinocchio::Model model;
    pinocchio::GeometryModel geometry;
    std::map<std::string, std::shared_ptr<coal::CollisionGeometry>> shapes;
    const robot::RobotModel& robot;

    explicit ReferenceGeometry(const robot::RobotModel& r) : robot(r)
    {
        pinocchio::urdf::buildModelFromXML(robot.getUrdfXml(), model);
        std::istringstream xml(robot.getUrdfXml());
        pinocchio::urdf::buildGeom(model, xml, pinocchio::COLLISION, geometry, robot::packageSearchRoots());
        for (auto& object : geometry.geometryObjects) {
            auto* mesh = dynamic_cast<coal::BVHModelBase*>(object.geometry.get());
            if (mesh) {
                mesh->buildConvexHull(true, "Qt");
                shapes[object.name] = mesh->convex;
            } else {
                shapes[object.name] = object.geometry;
            }
        }
    }

    /// Pinocchio's configuration for orca's joint positions (a mimic joint
    /// from its leader).
    Eigen::VectorXd configuration(const Eigen::VectorXd& joint_pos) const
    {
        Eigen::VectorXd q = pinocchio::neutral(model);
        const auto& names = robot.getJointNames();
        for (pinocchio::JointIndex j = 1; j < model.joints.size(); ++j) {
            const auto& name = model.names[j];
            const auto dof = std::find(names.begin(), names.end(), name);
            if (dof != names.end()) {
                q[model.idx_qs[j]] = joint_pos[dof - names.begin()];
                continue;
            }
            for (const auto& mimic : robot.getMimicJoints())
                if (mimic.name == name) {
                    const auto leader = std::find(names.begin(), names.end(), mimic.leader) - names.begin();
                    q[model.idx_qs[j]] = mimic.multiplier * joint_pos[leader] + mimic.offset;
                }
        }
        return q;
    }

    std::map<std::string, coal::Transform3s> placements(const Eigen::VectorXd& joint_pos) const
    {
        pinocchio::Data data(model);
        pinocchio::GeometryData geometry_data(geometry);
        pinocchio::updateGeometryPlacements(model, data, geometry, geometry_data, configuration(joint_pos));
        std::map<std::string, coal::Transform3s> placed;
        for (std::size_t i = 0; i < geometry.geometryObjects.size(); ++i) {
            const auto& oMg = geometry_data.oMg[i];
            placed[geometry.geometryObjects[i].name] = coal::Transform3s(oMg.rotation(), oMg.translation());
        }
        return placed;
    }

    static double distance(const coal::CollisionGeometry& a, const coal::Transform3s& pa,
                           const coal::CollisionGeometry& b, const coal::Transform3s& pb)
    {
        coal::DistanceRequest request;
        request.gjk_tolerance = 1e-12;
        coal::DistanceResult result;
        return coal::distance(&a, pa, &b, pb, request, result);
    }

    double pairDistance(const Eigen::VectorXd& joint_pos, const std::string& a, const std::string& b) const
    {
        const auto placed = placements(joint_pos);
        return distance(*shapes.at(a), placed.at(a), *shapes.at(b), placed.at(b));
    }

    double sphereDistance(const Eigen::VectorXd& joint_pos, const std::string& a, const coal::Sphere& sphere,
                          const Eigen::Vector3d& centre) const
    {
        const auto placed = placements(joint_pos);
        return distance(*shapes.at(a), placed.at(a), sphere, coal::Transform3s(Eigen::Matrix3d::Identity(), centre));
    }
};

const Eigen::VectorXd kPandaHome = (Eigen::VectorXd(8) << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02).finished();
const std::string kPandaSrdf = "package://example-robot-data/robots/panda_description/srdf/panda.srdf";

constraint::Obstacle sphereObstacle(const std::string& name, double radius, const Eigen::Vector3d& centre)
{
    constraint::Obstacle obstacle;
    obstacle.name = name;
    obstacle.shape = constraint::Obstacle::Shape::Sphere;
    obstacle.size = Eigen::VectorXd::Constant(1, radius);
    obstacle.pose.topRightCorner<3, 1>() = centre;
    return obstacle;
}

/// The central difference of f along t at 0.
template <class F>
double rateOf(F f, double h)
{
    return (f(h) - f(-h)) / (2.0 * h);
}

/// The second derivative, by the central difference of fourth order.
template <class F>
double secondOf(F f, double h)
{
    return (-f(2 * h) + 16 * f(h) - 30 * f(0.0) + 16 * f(-h) - f(-2 * h)) / (12.0 * h * h);
}

/// The row of a bounded pair.
int row(const constraint::CollisionAvoidanceConstraint& c, const constraint::CollisionAvoidanceConstraint::BoundedPair& pair)
{
    return static_cast<int>(&pair - c.getBoundedPairs().data());
}

} // namespace

// Every pair near an obstacle and every self pair of the Panda: the
// distance is Coal's between the shapes placed by Pinocchio, d_dot the
// derivative of that distance along the joints' motion, and d_ddot = (the
// row) ddq + bias its second derivative for a random joint acceleration
// (with the exact bias).
TEST(CollisionDistances, MatchCoalAndTheirRatesMatchFiniteDifferences)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const ReferenceGeometry reference(*robot);
    optim::Controller controller("c", robot);
    auto obstacles = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("obstacles");
    const Eigen::Vector3d centre(0.45, 0.1, 0.4);
    const double radius = 0.08;
    obstacles->addObstacle(sphereObstacle("ball", radius, centre));
    auto self = controller.addConstraint<constraint::SelfCollisionConstraint>("self");
    self->setSrdf(kPandaSrdf);
    for (auto* c : std::initializer_list<constraint::CollisionAvoidanceConstraint*>{obstacles.get(), self.get()}) {
        c->setExactAcceleration(true);
        c->setMinimumDistance(0.0);
        c->setInfluenceDistance(5.0); // every pair bounded
        c->setMaximumRows(64);
    }
    controller.activateTasksAndConstraints();
    const coal::Sphere ball(radius);

    std::mt19937 rng(3);
    int checked = 0, at_feature_change = 0;
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd q = test::randomWithin(robot->getJointPosMin(), robot->getJointPosMax(), rng);
        const Eigen::VectorXd v = test::randomVector(q.size(), rng);
        const Eigen::VectorXd a = test::randomVector(q.size(), rng, 3.0);
        robot->setRobotState(q, v);
        obstacles->update(0.0, 0.001);
        self->update(0.0, 0.001);
        ASSERT_EQ(obstacles->getBoundedPairs().size(), static_cast<std::size_t>(obstacles->getNumberOfPairs()));
        ASSERT_EQ(self->getBoundedPairs().size(), static_cast<std::size_t>(self->getNumberOfPairs()));
        for (const auto& pair : obstacles->getBoundedPairs()) {
            const auto& link = obstacles->getShapeName(pair.first);
            EXPECT_EQ(obstacles->getShapeName(pair.second), "ball");
            // Along q(t) = q + v t + a t^2 / 2 (the joints' motion of this state and acceleration).
            const auto d = [&](double t) {
                return reference.sphereDistance(q + t * v + 0.5 * t * t * a, link, ball, centre);
            };
            EXPECT_NEAR(pair.distance, d(0.0), 1e-9) << link;
            const double fd = rateOf(d, 1e-5);
            EXPECT_NEAR(pair.rate, fd, 1e-5 * std::max(1.0, std::abs(fd))) << link;
            const double second = secondOf(d, 1e-4);
            const double model = obstacles->getConstraintMatrix().row(row(*obstacles, pair)).dot(a) + pair.bias_acceleration;
            EXPECT_NEAR(model, second, 1e-5 * std::max(1.0, std::abs(second))) << link;
            ++checked;
        }
        for (const auto& pair : self->getBoundedPairs()) {
            const auto& first = self->getShapeName(pair.first);
            const auto& second = self->getShapeName(pair.second);
            const auto d = [&](double t) { return reference.pairDistance(q + t * v + 0.5 * t * t * a, first, second); };
            EXPECT_NEAR(pair.distance, d(0.0), 1e-9) << first << " - " << second;
            if (pair.distance <= 0.0)
                continue; // overlapping (a random posture): the depth's derivative is not the damper's concern
            const double fd = rateOf(d, 1e-5);
            EXPECT_NEAR(pair.rate, fd, 1e-5 * std::max(1.0, std::abs(fd))) << first << " - " << second;
            // Between two polytopes the distance is smooth but where the
            // closest features change (vertex, edge, face): a pair whose
            // differences at two steps disagree is at such a change.
            const double fdd = secondOf(d, 1e-4), coarser = secondOf(d, 2e-4);
            if (std::abs(fdd - coarser) > 1e-6 * std::max(1.0, std::abs(fdd))) {
                ++at_feature_change;
                continue;
            }
            const double model = self->getConstraintMatrix().row(row(*self, pair)).dot(a) + pair.bias_acceleration;
            EXPECT_NEAR(model, fdd, 1e-5 * std::max(1.0, std::abs(fdd))) << first << " - " << second;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
    EXPECT_LT(at_feature_change, checked / 20);
    std::printf("%d pairs checked, %d at a change of closest features left out\n", checked, at_feature_change);
}

// Each obstacle shape, at a pose with a rotation, against the Panda's hand:
// the distance is Coal's between the same shape built here (a mesh's
// convex hull) and the hand placed by Pinocchio.
TEST(CollisionDistances, EveryObstacleShapeMatchesCoal)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    robot->setRobotState(kPandaHome, Eigen::VectorXd::Zero(8));
    const ReferenceGeometry reference(*robot);
    const auto placed = reference.placements(kPandaHome);
    const Eigen::Vector3d hand = robot->getTransform("panda_hand").topRightCorner<3, 1>();
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()).matrix();
    pose.topRightCorner<3, 1>() = hand + Eigen::Vector3d(0.05, 0.02, -0.25);
    const std::string mesh = robot::resolvePackageUri(
        "package://example-robot-data/robots/panda_description/meshes/collision/link3.stl");
    coal::BVHModelPtr_t mesh_model = coal::MeshLoader().load(mesh, Eigen::Vector3d(1.0, 1.0, 1.2));
    mesh_model->buildConvexHull(true, "Qt");
    using Shape = constraint::Obstacle::Shape;
    const std::vector<std::tuple<Shape, Eigen::VectorXd, std::shared_ptr<coal::CollisionGeometry>>> shapes{
        {Shape::Sphere, Eigen::VectorXd::Constant(1, 0.06), std::make_shared<coal::Sphere>(0.06)},
        {Shape::Box, Eigen::Vector3d(0.1, 0.2, 0.05), std::make_shared<coal::Box>(0.1, 0.2, 0.05)},
        {Shape::Capsule, Eigen::Vector2d(0.04, 0.2), std::make_shared<coal::Capsule>(0.04, 0.2)},
        {Shape::Cylinder, Eigen::Vector2d(0.04, 0.2), std::make_shared<coal::Cylinder>(0.04, 0.2)},
        {Shape::Mesh, Eigen::Vector3d(1.0, 1.0, 1.2), mesh_model->convex},
    };
    for (const auto& [shape, size, coal_shape] : shapes) {
        optim::Controller controller("c", robot);
        auto constraint = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("avoid");
        constraint->setLinks({"panda_hand"});
        constraint->setInfluenceDistance(1.0);
        constraint::Obstacle obstacle;
        obstacle.name = constraint::toString(shape);
        obstacle.shape = shape;
        obstacle.size = size;
        obstacle.mesh = mesh;
        obstacle.pose = pose;
        constraint->addObstacle(obstacle);
        controller.activateTasksAndConstraints();
        constraint->update(0.0, 0.001);
        ASSERT_EQ(constraint->getBoundedPairs().size(), 1u) << obstacle.name;
        const double expected =
            ReferenceGeometry::distance(*reference.shapes.at("panda_hand_0"), placed.at("panda_hand_0"), *coal_shape,
                                        coal::Transform3s(pose.topLeftCorner<3, 3>(), pose.topRightCorner<3, 1>()));
        EXPECT_NEAR(constraint->getBoundedPairs()[0].distance, expected, 1e-9) << obstacle.name;
        EXPECT_GT(expected, 0.0) << obstacle.name;
    }
}

// A box on three prismatic joints facing a sphere: the distance is the gap
// between the box's face and the sphere, exactly quadratic along a motion
// of constant acceleration, so d_ddot = (row) ddq + bias is exact there.
TEST(CollisionDistances, SecondDerivativeOfATranslatingBoxIsExact)
{
    const std::string urdf = R"(<robot name="slider">
      <link name="base"/>
      <link name="x"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="y"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="block">
        <inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.4 0.4"/></geometry></collision>
      </link>
      <joint name="jx" type="prismatic"><parent link="base"/><child link="x"/><axis xyz="1 0 0"/>
        <limit lower="-1" upper="1" effort="100" velocity="10"/></joint>
      <joint name="jy" type="prismatic"><parent link="x"/><child link="y"/><axis xyz="0 1 0"/>
        <limit lower="-1" upper="1" effort="100" velocity="10"/></joint>
      <joint name="jz" type="prismatic"><parent link="y"/><child link="block"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="100" velocity="10"/></joint>
    </robot>)";
    auto robot = std::make_shared<robot::RobotModel>();
    robot->loadModelFromString(urdf);
    optim::Controller controller("c", robot);
    auto constraint = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("wall");
    const Eigen::Vector3d centre(0.6, 0.05, -0.02);
    const double radius = 0.1;
    constraint->addObstacle(sphereObstacle("ball", radius, centre));
    constraint->setInfluenceDistance(1.0);
    controller.activateTasksAndConstraints();

    const Eigen::Vector3d q0(0.05, 0.02, 0.01), v(0.3, -0.2, 0.1), a(-0.7, 0.4, 0.5);
    // The gap between the face x = q_x + 0.2 and the sphere, along x.
    const auto gap = [&](double t) {
        const Eigen::Vector3d q = q0 + v * t + 0.5 * a * t * t;
        return centre.x() - radius - (q.x() + 0.2);
    };
    robot->setRobotState(q0, v);
    constraint->update(0.0, 0.001);
    ASSERT_EQ(constraint->getBoundedPairs().size(), 1u);
    const auto& pair = constraint->getBoundedPairs()[0];
    EXPECT_NEAR(pair.distance, gap(0.0), 1e-12);
    EXPECT_NEAR(pair.rate, rateOf(gap, 1e-4), 1e-9);
    const double h = 1e-3;
    const double second = (gap(h) - 2.0 * gap(0.0) + gap(-h)) / (h * h);
    const double model = constraint->getConstraintMatrix().row(0).dot(a) + pair.bias_acceleration;
    EXPECT_NEAR(model, second, 1e-6 * std::abs(second));
    EXPECT_NEAR(model, -a.x(), 1e-9);
}

// Rows appear for the pairs within the influence distance only, and the
// budget keeps the closest.
TEST(CollisionRows, APairBeyondTheInfluenceDistanceAddsNoRow)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    robot->setRobotState(kPandaHome, Eigen::VectorXd::Zero(8));
    optim::Controller controller("c", robot);
    auto constraint = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("obstacles");
    constraint->setLinks({"panda_hand"});
    constraint->setMaximumRows(4);
    const Eigen::Vector3d hand = robot->getTransform("panda_hand").topRightCorner<3, 1>();
    constraint->addObstacle(sphereObstacle("far", 0.05, hand + Eigen::Vector3d(0.0, 0.0, 1.0)));
    controller.activateTasksAndConstraints();
    ASSERT_EQ(constraint->getNumberOfPairs(), 1);

    ASSERT_TRUE(controller.update(0.0, 0.001));
    EXPECT_TRUE(constraint->getBoundedPairs().empty());
    EXPECT_EQ(constraint->getConstraintMatrix().rows(), 4);
    // Its rows bound nothing: 0 >= lb with lb < 0.
    EXPECT_TRUE(constraint->getConstraintMatrix().isZero(0.0));
    EXPECT_TRUE((constraint->getLowerBound().array() < 0.0).all());
    EXPECT_TRUE(constraint->getUpperBound().array().isInf().all());

    // Within the influence distance of the hand: one row, a real bound.
    ASSERT_TRUE(constraint->setObstaclePose("far", [&] {
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        pose.topRightCorner<3, 1>() = hand + Eigen::Vector3d(0.0, 0.0, -0.15);
        return pose;
    }()));
    ASSERT_TRUE(controller.update(0.001, 0.001));
    ASSERT_EQ(constraint->getBoundedPairs().size(), 1u) << constraint->getSmallestDistance();
    EXPECT_LT(constraint->getBoundedPairs()[0].distance, constraint->getInfluenceDistance());
    EXPECT_FALSE(constraint->getConstraintMatrix().row(0).isZero(0.0));
    EXPECT_TRUE(std::isfinite(constraint->getLowerBound()[0]));
    EXPECT_TRUE(constraint->getConstraintMatrix().bottomRows(3).isZero(0.0));
    EXPECT_FALSE(constraint->setObstaclePose("nowhere", Eigen::Matrix4d::Identity()));
    EXPECT_FALSE(constraint->setObstaclePose("far", Eigen::Matrix4d::Zero()));
}

TEST(CollisionRows, SelfPairsLeaveOutAdjacentLinksAndTheSrdfsPairs)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("c", robot);
    auto self = controller.addConstraint<constraint::SelfCollisionConstraint>("self");
    const int all = self->getNumberOfPairs();
    for (const auto& [a, b] : self->getLinkPairs()) {
        EXPECT_NE(a, b);
        EXPECT_FALSE(a == "panda_link3" && b == "panda_link4") << "adjacent links are left out";
    }
    self->setSrdf(kPandaSrdf);
    const int with_srdf = self->getNumberOfPairs();
    EXPECT_LT(with_srdf, all);
    // The SRDF's pairs, read by Pinocchio's own reader, are the ones left out.
    ReferenceGeometry reference(*robot);
    reference.geometry.addAllCollisionPairs();
    pinocchio::srdf::removeCollisionPairs(reference.model, reference.geometry,
                                          robot::resolvePackageUri(kPandaSrdf));
    int expected = 0;
    for (const auto& pair : reference.geometry.collisionPairs) {
        const auto ja = reference.geometry.geometryObjects[pair.first].parentJoint;
        const auto jb = reference.geometry.geometryObjects[pair.second].parentJoint;
        expected += reference.model.parents[ja] != jb && reference.model.parents[jb] != ja;
    }
    EXPECT_EQ(with_srdf, expected);
    const auto pairs = self->getLinkPairs();
    const auto hand_link5 = std::count_if(pairs.begin(), pairs.end(), [](const auto& p) {
        return (p.first == "panda_link5" && p.second == "panda_hand") ||
               (p.first == "panda_hand" && p.second == "panda_link5");
    });
    self->removePair("panda_hand", "panda_link5");
    EXPECT_EQ(self->getNumberOfPairs(), with_srdf - hand_link5);
    EXPECT_THROW(self->removePair("panda_hand", "no_such_link"), Error);
    EXPECT_EQ(self->getNumberOfPairs(), with_srdf - hand_link5); // unchanged by the refused removal
    EXPECT_THROW(self->setSrdf("/no/such.srdf"), Error);
}

TEST(CollisionRows, BadSettingsAreRefusedNamingWhatWasExpected)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("c", robot);
    auto c = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("obstacles");
    EXPECT_THROW(c->setMinimumDistance(-0.01), Error);
    EXPECT_THROW(c->setMinimumDistance(0.2), Error); // above the influence distance
    EXPECT_THROW(c->setInfluenceDistance(0.005), Error);
    EXPECT_THROW(c->setDamping(0.0), Error);
    EXPECT_THROW(c->setMaximumRows(0), Error);
    EXPECT_THROW(c->setLinks({"no_such_link"}), Error);
    EXPECT_THROW(c->setLinks({"panda_link8"}), Error); // a frame without geometry
    auto box = sphereObstacle("box", 0.1, Eigen::Vector3d::Zero());
    box.shape = constraint::Obstacle::Shape::Box;
    EXPECT_THROW(c->addObstacle(box), Error); // one size for a box
    box.size = Eigen::Vector3d(0.1, 0.2, 0.3);
    c->addObstacle(box);
    EXPECT_THROW(c->addObstacle(box), Error); // the same name again
    auto mesh = sphereObstacle("mesh", 1.0, Eigen::Vector3d::Zero());
    mesh.shape = constraint::Obstacle::Shape::Mesh;
    mesh.size = Eigen::Vector3d::Ones();
    mesh.mesh = "/no/such/mesh.stl";
    EXPECT_THROW(c->addObstacle(mesh), Error);
    EXPECT_THROW(constraint::obstacleShapeFromString("cone"), Error);
    EXPECT_EQ(c->getObstacles().size(), 1u);
}

namespace {

struct AvoidanceCase {
    optim::QPSolverImplType backend;
    bool reduced;
};

/// The hand driven to the centre of a sphere in front of it by a stiff
/// Cartesian task, for 1.5 s on the simulated Panda; returns the smallest
/// distance between the hand and the sphere (by the reference geometry).
double smallestHandDistance(const AvoidanceCase& c, bool constrained, double minimum, int* failures)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    runtime::SimulatedRobot simulated(test::kPandaUrdf, kPandaHome, 0.001, 2);
    simulated.readState(*robot);
    const ReferenceGeometry reference(*robot);
    optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted, c.backend);
    controller.setProblemReduction(c.reduced);
    const Eigen::Matrix4d start = robot->getTransform("panda_hand");
    const Eigen::Vector3d centre = start.topRightCorner<3, 1>() + Eigen::Vector3d(0.0, 0.0, -0.25);
    const double radius = 0.06;
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("panda_hand");
    servo->pid()->setProportionalGain(100.0);
    servo->pid()->setDerivativeGain(20.0);
    auto hand = controller.addTask<task::CartesianTask>("hand");
    hand->setServoController(servo);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->setWeight(1e-4);
    posture->pid()->setProportionalGain(25.0);
    posture->pid()->setDerivativeGain(10.0);
    posture->setDesired(kPandaHome, Eigen::VectorXd::Zero(8), Eigen::VectorXd::Zero(8));
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    if (constrained) {
        auto avoid = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("avoid");
        avoid->setLinks({"panda_hand", "panda_link7", "panda_leftfinger", "panda_rightfinger"});
        avoid->addObstacle(sphereObstacle("ball", radius, centre));
        avoid->setMinimumDistance(minimum);
        avoid->setInfluenceDistance(0.08);
    }
    controller.activateTasksAndConstraints();
    Eigen::Matrix4d target = start;
    target.topRightCorner<3, 1>() = centre;
    servo->setDesiredPose(target);
    const coal::Sphere ball(radius);
    double smallest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 1500; ++k) {
        simulated.readState(*robot);
        if (!controller.update(k * 0.001, 0.001))
            ++*failures;
        simulated.writeCommand(controller);
        for (const std::string shape : {"panda_hand_0", "panda_link7_0"})
            smallest = std::min(smallest, reference.sphereDistance(simulated.jointPositions(), shape, ball, centre));
    }
    return smallest;
}

class KeepsAway : public ::testing::TestWithParam<AvoidanceCase> {};

} // namespace

TEST_P(KeepsAway, AHandDrivenIntoASphereStaysAtTheMinimumDistance)
{
    const double minimum = 0.02;
    int failures = 0;
    const double free = smallestHandDistance(GetParam(), false, minimum, &failures);
    EXPECT_LT(free, 0.0) << "without the constraint the hand goes into the sphere";
    const double kept = smallestHandDistance(GetParam(), true, minimum, &failures);
    EXPECT_EQ(failures, 0);
    EXPECT_GE(kept, minimum - 1e-3);
    EXPECT_LT(kept, minimum + 5e-3) << "the task still brings the hand to the margin";
    std::printf("smallest hand distance: %.4f m with the constraint (minimum %.3f), %.4f m without\n", kept,
                minimum, free);
}

INSTANTIATE_TEST_SUITE_P(
    Backends, KeepsAway,
    ::testing::Values(AvoidanceCase{optim::QPSolverImplType::eiquadprog, true},
                      AvoidanceCase{optim::QPSolverImplType::eiquadprog, false},
                      AvoidanceCase{optim::QPSolverImplType::proxqp, true},
                      AvoidanceCase{optim::QPSolverImplType::proxqp, false},
                      AvoidanceCase{optim::QPSolverImplType::qpOASES, true},
                      AvoidanceCase{optim::QPSolverImplType::qpOASES, false},
                      AvoidanceCase{optim::QPSolverImplType::daqp, true},
                      AvoidanceCase{optim::QPSolverImplType::daqp, false}),
    [](const auto& info) {
        return std::string(optim::toString(info.param.backend)) + (info.param.reduced ? "Reduced" : "Full");
    });
