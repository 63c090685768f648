#pragma once

#include <orca/robot/RobotModel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

namespace orca::test {

inline const std::string kPandaUrdf = "package://example-robot-data/robots/panda_description/urdf/panda.urdf";
inline const std::string kTalosUrdf = "package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf";

inline std::shared_ptr<robot::RobotModel> loadRobot(const std::string& url,
                                                    robot::BaseType base = robot::BaseType::Fixed)
{
    auto robot = std::make_shared<robot::RobotModel>();
    robot->loadModelFromFile(url, base);
    return robot;
}

/// "Panda" / "Talos": readable names for tests parameterised by (URDF, base type).
inline std::string robotName(const ::testing::TestParamInfo<std::pair<std::string, robot::BaseType>>& info)
{
    return info.param.first.find("talos") != std::string::npos ? "Talos" : "Panda";
}

/// Uniform in [min, max] where the limits are finite, in [-1, 1] elsewhere.
inline Eigen::VectorXd randomWithin(const Eigen::VectorXd& min, const Eigen::VectorXd& max, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Eigen::VectorXd x(min.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double lo = std::isfinite(min[i]) ? min[i] : -1.0;
        const double hi = std::isfinite(max[i]) ? max[i] : 1.0;
        x[i] = lo + (hi - lo) * u(rng);
    }
    return x;
}

inline Eigen::VectorXd randomVector(Eigen::Index n, std::mt19937& rng, double scale = 1.0)
{
    std::uniform_real_distribution<double> u(-scale, scale);
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i)
        x[i] = u(rng);
    return x;
}

/// A random rigid transform.
inline Eigen::Matrix4d randomPose(std::mt19937& rng)
{
    const Eigen::VectorXd r = randomVector(7, rng);
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = Eigen::Quaterniond(r[0], r[1], r[2], r[3]).normalized().toRotationMatrix();
    T.topRightCorner<3, 1>() = r.tail<3>();
    return T;
}

/// Sets a random state within the joint limits, with a random base pose and twist on a floating base.
inline void setRandomState(robot::RobotModel& robot, std::mt19937& rng)
{
    const int n = robot.getNrOfDegreesOfFreedom();
    const Eigen::VectorXd q = randomWithin(robot.getJointPosMin(), robot.getJointPosMax(), rng);
    const Eigen::VectorXd qd = randomVector(n, rng);
    if (robot.isFloatingBase())
        robot.setRobotState(randomPose(rng), q, randomVector(6, rng), qd, Eigen::Vector3d(0, 0, -9.81));
    else
        robot.setRobotState(q, qd);
}

} // namespace orca::test
