#include <orca/formulation/Formulation.h>

namespace orca::optim {

void Formulation::clear()
{
    tasks.clear();
    constraints.clear();
    regularisation = WeightedRows();
}

void Formulation::appendTasks(std::vector<WeightedRows>& rows, int level) const
{
    for (const auto& task : tasks)
        if (level < 0 || task.level == level)
            rows.push_back(task);
}

bool Formulation::findNonFinite(std::string& message) const
{
    const auto nonFinite = [](const WeightedRows& rows) {
        return !rows.function->E().allFinite() || !rows.function->f().allFinite();
    };
    const auto task = [&](const WeightedRows& rows) {
        message = "task '" + *rows.name + "' gave a NaN or an infinity in E or f";
        return true;
    };
    if (regularisation.function && nonFinite(regularisation))
        return task(regularisation);
    for (const auto& rows : tasks)
        if (nonFinite(rows))
            return task(rows);
    for (const auto& rows : constraints) {
        const auto& function = *rows.function;
        if (!function.C().allFinite() || function.lowerBound().hasNaN() || function.upperBound().hasNaN()) {
            message = "constraint '" + *rows.name + "' gave a NaN or an infinity in C, or a NaN bound";
            return true;
        }
    }
    return false;
}

} // namespace orca::optim
