#include <orca/common/Error.h>
#include <orca/task/GenericTask.h>

#include <cmath>

namespace orca::task {

GenericTask::GenericTask(std::string name, optim::ControlVariable variable)
    : TaskBase(std::move(name), variable)
{
}

void GenericTask::setWeight(double weight)
{
    if (!(weight >= 0.0) || !std::isfinite(weight))
        throw Error("task '" + getName() + "': weight is " + std::to_string(weight) +
                    ", expected a finite value >= 0");
    weight_ = weight;
}

void GenericTask::setNormWeights(const Eigen::VectorXd& weights)
{
    try {
        norm_.setNormWeights(weights);
    } catch (const Error& e) {
        throw Error("task '" + getName() + "': " + e.what());
    }
}

void GenericTask::setPriorityLevel(int level)
{
    if (level < 0)
        throw Error("task '" + getName() + "': priority level is " + std::to_string(level) +
                    ", expected >= 0 (0 is the highest)");
    priority_level_ = level;
}

void GenericTask::onUpdate(double current_time, double dt)
{
    onUpdateAffineFunction(current_time, dt);
    norm_.invalidateQuadraticCost(); // E' W E and E' W f: computed if the full problem asks for them
}

} // namespace orca::task
