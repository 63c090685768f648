#pragma once

#include <orca/constraint/GenericConstraint.h>

namespace orca::constraint {

/// tau_fb = 0: the floating base has no actuator. An equality on the
/// floating-base wrench of X (6 rows on a floating base, none on a fixed
/// one); the controller always holds one, beside the dynamics equation.
class FloatingBaseNotActuatedConstraint : public GenericConstraint {
public:
    explicit FloatingBaseNotActuatedConstraint(std::string name = "FloatingBaseNotActuated");

    /// No motor can give a floating-base wrench.
    bool canBeSoft() const override { return false; }
    /// Its rows are the identity on tau_fb: they give it (0).
    optim::DeterminedColumns determinedColumns() const override { return {0, getSegments().front()}; }

protected:
    void onResize() override;
    void onUpdateConstraintFunction(double, double) override {}
};

} // namespace orca::constraint
