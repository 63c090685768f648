#pragma once

#include <orca/formulation/ControlVariableMapping.h>
#include <orca/math/WeightedEuclidianNormFunction.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace orca::optim {

/// A correction of rank k to an identity task's rows, for a task that sees X
/// through a projector of low rank (ResolutionStrategy::Generalized's view of
/// a posture below a few rows of other tasks):
///     x_S + f  becomes  x_S + f - K (B x_C - b)
/// with C the first B.cols() columns of X. Only the first `rank` columns of
/// K, rows of B and entries of b are read, so that buffers sized once serve
/// any rank: B's rows are the capacity, by which the assembler sizes its own.
struct LowRankCorrection {
    int rank = 0;
    Eigen::MatrixXd K; ///< rows x (at least rank)
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> B; ///< (at least rank) x C
    Eigen::VectorXd b;
};

/// What a task gives the cost each cycle, as plain data:
///     w || E x_S + f ||^2_W
/// on the columns S of X (one or more segments, in the column order of E),
/// with w the task's weight times its ramp. The rows are views of the
/// matrices their writer keeps; they hold while it is not resized.
struct WeightedRows {
    const math::WeightedEuclidianNormFunction* function = nullptr; ///< E, f and W
    const std::vector<Segment>* columns = nullptr;                 ///< S
    double weight = 0.0;                                           ///< w
    int level = 0;                                                 ///< the priority level, 0 the highest
    const std::string* name = nullptr;                             ///< who wrote them, for messages
    /// Read by the QP's cost, for an identity task only (QPAssembler's build
    /// and buildLowerLevelCost refuse it on another); a cascade's held rows
    /// (HeldLevels) are a task's own, so only a one-QP strategy gives one.
    /// None for a task as it is.
    const LowRankCorrection* correction = nullptr;

    int rows() const { return function->rows(); }
};

} // namespace orca::optim
