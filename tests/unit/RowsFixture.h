#pragma once

// A small problem written directly as rows, without a robot: X of 8
// entries, columns 0-3 "accelerations", 4-5 given by a determining block
// (as the dynamics gives the torques), 6-7 "wrenches".
#include <orca/formulation/BoundedRows.h>
#include <orca/formulation/WeightedRows.h>

#include <random>
#include <string>
#include <vector>

namespace orca::test {

struct RowsFixture {
    static constexpr int kSize = 8;
    std::mt19937 rng{21};
    std::vector<optim::Segment> all{{0, kSize}}, torques{{4, 2}};
    math::WeightedEuclidianNormFunction task_function, regularisation_function;
    math::ConstraintFunction determining, equality, inequality, bound;
    std::string task_name = "task", regularisation_name = "regularisation", determining_name = "determining",
                equality_name = "equality", inequality_name = "inequality", bound_name = "bound";

    Eigen::MatrixXd random(int rows, int cols)
    {
        std::normal_distribution<double> normal;
        Eigen::MatrixXd M(rows, cols);
        for (Eigen::Index k = 0; k < M.size(); ++k)
            M.data()[k] = normal(rng);
        return M;
    }

    RowsFixture()
    {
        task_function.resize(6, kSize);
        task_function.E() = random(6, kSize);
        task_function.f() = random(6, 1);
        Eigen::VectorXd W(6);
        W << 1, 2, 0.5, 1, 3, 1;
        task_function.setNormWeights(W);
        regularisation_function.setIdentity(kSize);
        // X[4 + k] + sum_j a_kj X[j] = b_k, the other determined column 0.
        determining.resize(2, kSize);
        determining.C() = random(2, kSize);
        determining.C().middleCols(4, 2).setIdentity();
        determining.lowerBound() = random(2, 1);
        determining.upperBound() = determining.lowerBound();
        equality.resize(2, kSize);
        equality.C() = random(2, kSize);
        equality.lowerBound() = random(2, 1);
        equality.upperBound() = equality.lowerBound();
        inequality.resize(3, kSize);
        inequality.C() = random(3, kSize);
        inequality.lowerBound().setConstant(-0.3);
        inequality.upperBound().setConstant(0.2);
        bound.resize(2, 2);
        bound.C().setIdentity();
        bound.lowerBound().setConstant(-0.5);
        bound.upperBound().setConstant(0.5);
    }

    std::vector<optim::WeightedRows> cost() const
    {
        return {{&regularisation_function, &all, 1e-3, 0, &regularisation_name},
                {&task_function, &all, 0.7, 0, &task_name}};
    }
    std::vector<optim::BoundedRows> constraints() const
    {
        return {{&determining, &all, false, 0.0, {0, {4, 2}}, &determining_name},
                {&equality, &all, false, 0.0, {}, &equality_name},
                {&inequality, &all, false, 0.0, {}, &inequality_name},
                {&bound, &torques, true, 0.0, {}, &bound_name}};
    }
};

} // namespace orca::test
