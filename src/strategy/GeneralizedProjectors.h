#pragma once

#include <orca/formulation/Formulation.h>

#include <Eigen/Core>

#include <vector>

namespace orca::optim {

/// The tasks of ResolutionStrategy::Generalized, as its one QP sees them.
///
/// Generalized hierarchical control (Liu, Tan, Padois, "Generalized
/// hierarchical control", Autonomous Robots 40, 2016) gives every ordered
/// pair of tasks a priority alpha_ij in [0, 1], how strictly task j is above
/// task i (Formulation::priorities), and builds for each task a generalized
/// projector: stack the rows of every task j with alpha_ij > 0 (W^1/2 E_j on
/// the generalised acceleration dnu), in order of decreasing alpha_ij, and
/// orthonormalise them (Gram-Schmidt; a row dependent on those before adds
/// nothing): rows b_k, each with the alpha of the row it came from. Then
///     P_i = I - sum_k alpha_k b_k b_k'.
/// With every alpha 1, P_i is the projector onto the null space of the tasks
/// above i; with every alpha 0 it is I; in between it shrinks those
/// directions by 1 - alpha, continuously. Each alpha_ij comes times the
/// ramp factor of j, so that a task being activated takes its priority as it
/// comes in.
///
/// How it is realised on the QP. The paper gives each task its own copy of
/// the acceleration, dnu = sum_i P_i dnu_i, each copy minimising its task
/// alone. Here the projector acts on what a task sees instead: with dnu_i*
/// the least acceleration task i asks for, its cost is (for a task on dnu)
///     w_i || W_i^1/2 E_i P_i (dnu - dnu_i*) ||^2,
/// in the one weighted QP on X of OneLevelWeighted, with every constraint
/// hard and the reduction of the problem as usual. A task blind to the
/// directions of the tasks above it cannot pull on them: with alpha 1 those
/// directions are decided by the higher tasks alone, which get their result
/// alone, and the lower task is optimal in their null space (for a lower
/// task spanning every joint, exactly the strict hierarchy's result; like the
/// paper, a lower task does not compensate for what the higher ones move in
/// its own rows). With every alpha 0 the QP is that of OneLevelWeighted,
/// which the paper's copies do not reduce to (they would sum each task's
/// solution alone). In between, a lower task weighs (1 - alpha)^2 in the
/// directions of a higher one, its target unchanged: the command moves
/// continuously and monotonically with alpha, so priorities can be exchanged
/// smoothly. Tasks on other variables than dnu (wrenches, torques) take no
/// part in the priorities, and the columns of task rows outside dnu are seen
/// as they are.
class GeneralizedProjectors {
public:
    /// Orthonormal rows, one after the other in memory (Gram-Schmidt reads
    /// and writes whole rows).
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

    /// This cycle's cost rows for the QP: the regularisation, then each task
    /// as it is, or, for a task on dnu with a task above it, as it sees dnu
    /// through its projector: on the whole X (dnu alone when the task is on
    /// dnu alone),
    ///     w || W^1/2 (E_a P dnu + E_r r + f) + W^1/2 E_a (I - P) dnu* ||^2,
    /// E_a its columns on dnu, E_r those on the rest r of X, dnu* =
    /// (W^1/2 E_a)^+ (-W^1/2 f) the least acceleration it asks for (up to a
    /// constant when E_a has dependent rows). An identity task (a posture)
    /// keeps its own rows with a correction of the rank of the rows above it
    /// (WeightedRows::correction): its view is S (I - B'AB) dnu, the identity
    /// less K B with K = S B'A, which the assembler adds as products of that
    /// rank rather than as rows x nv dense rows. No allocation after a
    /// task's first cycle, whatever the priorities do.
    const std::vector<WeightedRows>& project(const Formulation& formulation);

private:
    /// A task on dnu: its rows there and elsewhere, and how it sees dnu.
    struct Prioritised {
        const WeightedRows* task;
        int index;                       ///< in the formulation's tasks
        Eigen::VectorXd sqrt_weights;    ///< W^1/2 (its diagonal)
        Eigen::VectorXd offset;          ///< W^1/2 f
        Rows basis;                      ///< Q: orthonormal rows (zero for a dependent one)
        Eigen::MatrixXd in_basis;        ///< L: W^1/2 E_a = L Q
        Eigen::VectorXd desired;         ///< dnu* = (W^1/2 E_a)^+ (-W^1/2 f)
        Rows above;                      ///< B: the orthonormal rows above it (first above_rows)
        Eigen::VectorXd above_alpha;     ///< A: their alphas
        int above_rows = 0;
        LowRankCorrection correction;    ///< an identity task's view: its rows less K (B dnu - b)
        // A task that is not an identity: its rows, and its view as dense rows.
        Eigen::MatrixXd on_acceleration; ///< W^1/2 E_a (rows x nv)
        Eigen::MatrixXd on_rest;         ///< W^1/2 E on X's other columns
        Eigen::VectorXd coordinates;     ///< z: dnu* = Q' z
        Eigen::MatrixXd along_above;     ///< E_a B' A
        Eigen::VectorXd desired_above;   ///< B dnu*
        Eigen::MatrixXd seen;            ///< W^1/2 E_a P
        Eigen::VectorXd seen_offset;     ///< the view's offset
        math::WeightedEuclidianNormFunction view; ///< [W^1/2 E_a P | W^1/2 E_r], its offset, W = 1
        std::vector<Segment> view_columns;        ///< dnu, or all of X
    };
    /// B and A of task `own`: P = I - B' A B (those of an earlier task
    /// with the same tasks above it, at the same alphas, when there is one).
    void generalizedProjector(int own);
    /// dnu* of a task, from its orthonormal rows (an identity task's directly).
    void leastAcceleration(Prioritised& p) const;
    /// The view's rows and offset.
    static void seeThroughProjector(Prioritised& p);
    /// An identity task's view, its own rows corrected: E_a P = S - (S B'A) B
    /// is the identity less rank k (the rows above), kept so for the
    /// assembler instead of rows x nv dense rows.
    void correctIdentityTask(Prioritised& p);
    /// The view as rows on its columns, with the task's weight.
    WeightedRows viewOf(Prioritised& p) const;

    std::vector<Prioritised> prioritised_;
    std::vector<WeightedRows> cost_;
    Eigen::MatrixXd alpha_; ///< alpha(i, j): how strictly prioritised task j is above i
    Rows stack_;
    Eigen::VectorXd residual_, along_; ///< Gram-Schmidt's buffers
    std::vector<int> order_;
    std::vector<std::vector<int>> orders_; ///< per task, the order its projector was made from
    int nv_ = 0;
};

} // namespace orca::optim
