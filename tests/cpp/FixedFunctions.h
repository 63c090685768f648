#pragma once

// A task and a constraint with given constant functions: the smallest user
// extensions, and a way to pose arbitrary QPs through the real pipeline.
#include <orca/constraint/GenericConstraint.h>
#include <orca/task/GenericTask.h>

namespace orca::test {

class FixedQuadraticTask : public task::GenericTask {
public:
    FixedQuadraticTask(std::string name, optim::ControlVariable variable, Eigen::MatrixXd E, Eigen::VectorXd f)
        : GenericTask(std::move(name), variable), E_(std::move(E)), f_(std::move(f))
    {
    }

protected:
    void onResize() override { euclidianNorm().resize(static_cast<int>(E_.rows()), getVariableSize()); }
    void onUpdateAffineFunction(double, double) override
    {
        euclidianNorm().E() = E_;
        euclidianNorm().f() = f_;
    }

private:
    Eigen::MatrixXd E_;
    Eigen::VectorXd f_;
};

class FixedLinearConstraint : public constraint::GenericConstraint {
public:
    FixedLinearConstraint(std::string name, optim::ControlVariable variable, Eigen::MatrixXd C, Eigen::VectorXd lb,
                          Eigen::VectorXd ub)
        : GenericConstraint(std::move(name), variable), C_(std::move(C)), lb_(std::move(lb)), ub_(std::move(ub))
    {
    }

protected:
    void onResize() override { constraintFunction().resize(static_cast<int>(C_.rows()), getVariableSize()); }
    void onUpdateConstraintFunction(double, double) override
    {
        constraintFunction().C() = C_;
        constraintFunction().lowerBound() = lb_;
        constraintFunction().upperBound() = ub_;
    }

private:
    Eigen::MatrixXd C_;
    Eigen::VectorXd lb_, ub_;
};

} // namespace orca::test
