#include "optim/ContradictoryEqualities.h"

#include <orca/optim/Problem.h>

#include <Eigen/QR>

#include <vector>

namespace orca::optim {

bool equalitiesContradict(const Eigen::MatrixXd& C, const Eigen::VectorXd& d)
{
    Eigen::MatrixXd augmented(C.rows(), C.cols() + 1);
    augmented << C, d;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_C(C), qr_augmented(augmented);
    qr_C.setThreshold(1e-9);
    qr_augmented.setThreshold(1e-9);
    return qr_augmented.rank() > qr_C.rank();
}

bool equalitiesContradict(const Problem& problem)
{
    const auto& A = problem.getConstraintMatrix();
    const auto& lbA = problem.getLowerBound();
    const auto& ubA = problem.getUpperBound();
    const auto& lb = problem.getVariableLowerBound();
    const auto& ub = problem.getVariableUpperBound();
    std::vector<Eigen::Index> rows, variables;
    for (Eigen::Index i = 0; i < A.rows(); ++i)
        if (lbA[i] == ubA[i])
            rows.push_back(i);
    for (Eigen::Index i = 0; i < lb.size(); ++i)
        if (lb[i] == ub[i])
            variables.push_back(i);
    const auto count = static_cast<Eigen::Index>(rows.size() + variables.size());
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(count, A.cols());
    Eigen::VectorXd d(count);
    Eigen::Index k = 0;
    for (const auto i : rows) {
        C.row(k) = A.row(i);
        d[k++] = lbA[i];
    }
    for (const auto i : variables) {
        C(k, i) = 1.0;
        d[k++] = lb[i];
    }
    return equalitiesContradict(C, d);
}

} // namespace orca::optim
