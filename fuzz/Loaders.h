#pragma once
// What the fuzz harnesses and their regression test do with one input: load
// it, and use what loaded. orca::Error is the only way to refuse an input;
// any other exception leaves these functions (a bug to fix).
#include <orca/orca.h>

#include <string>

namespace orca::fuzz {

/// A YAML configuration; one control cycle if it gives a controller.
inline void loadConfiguration(const std::string& yaml)
{
    try {
        const auto config = common::ControllerConfiguration::fromString(yaml);
        if (config.controller)
            config.controller->update(0.0, 0.001);
    } catch (const Error&) {
    }
}

/// A URDF, on a fixed and on a floating base; the dynamics at rest if it loads.
inline void loadUrdf(const std::string& urdf)
{
    for (const auto base : {robot::BaseType::Fixed, robot::BaseType::Floating}) {
        try {
            robot::RobotModel robot("fuzzed");
            robot.loadModelFromString(urdf, base);
            const int n = robot.getNrOfDegreesOfFreedom();
            if (base == robot::BaseType::Fixed)
                robot.setRobotState(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
            robot.getMassMatrix();
        } catch (const Error&) {
        }
    }
}

} // namespace orca::fuzz
