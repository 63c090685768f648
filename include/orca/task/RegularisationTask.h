#pragma once

#include <orca/task/GenericTask.h>

namespace orca::task {

/// Keeps a control variable small:  min || x ||^2,  E = I, f = 0.
/// The controller adds one on X with a tiny weight so that the QP is
/// strictly convex; add others (e.g. on JointTorque) to shape the solution.
template <optim::ControlVariable Variable>
class RegularisationTask : public GenericTask {
public:
    explicit RegularisationTask(std::string name);

protected:
    void onResize() override;
    void onUpdateAffineFunction(double, double) override {}
};

extern template class RegularisationTask<optim::ControlVariable::X>;
extern template class RegularisationTask<optim::ControlVariable::GeneralisedAcceleration>;
extern template class RegularisationTask<optim::ControlVariable::FloatingBaseAcceleration>;
extern template class RegularisationTask<optim::ControlVariable::JointAcceleration>;
extern template class RegularisationTask<optim::ControlVariable::GeneralisedTorque>;
extern template class RegularisationTask<optim::ControlVariable::FloatingBaseWrench>;
extern template class RegularisationTask<optim::ControlVariable::JointTorque>;
extern template class RegularisationTask<optim::ControlVariable::ExternalWrench>;
extern template class RegularisationTask<optim::ControlVariable::ExternalWrenches>;

} // namespace orca::task
