#pragma once

#include <orca/common/Error.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/robot/RobotModel.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// Per-joint limits as every joint-limit constraint takes them: equal sizes,
/// one entry per degree of freedom once the robot is known, min <= max and
/// no NaN (orca::Error naming the constraint otherwise).
inline void checkJointLimits(const GenericConstraint& constraint, const Eigen::VectorXd& min,
                             const Eigen::VectorXd& max)
{
    const std::string& name = constraint.getName();
    if (min.size() != max.size())
        throw Error("'" + name + "': limits have sizes " + std::to_string(min.size()) + " and " +
                    std::to_string(max.size()) + ", expected equal sizes");
    if (constraint.hasRobotModel() && min.size() != constraint.robot().getNrOfDegreesOfFreedom())
        throw Error("'" + name + "': limits have size " + std::to_string(min.size()) + ", expected " +
                    std::to_string(constraint.robot().getNrOfDegreesOfFreedom()) + " (one per degree of freedom)");
    if (min.hasNaN() || max.hasNaN() || (min.array() > max.array()).any())
        throw Error("'" + name + "': limits must satisfy min <= max and contain no NaN");
}

} // namespace orca::constraint
