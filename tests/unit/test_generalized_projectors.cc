// GeneralizedProjectors: a task whose E is the identity (the posture's
// kind) takes its orthonormal rows as they are, without Gram-Schmidt, and is
// seen as its own rows with a low-rank correction; what the QP sees of it
// and of the task it is above must be what the same task written with an
// explicit identity E, through Gram-Schmidt and dense rows, gives.
#include "strategy/GeneralizedProjectors.h"

#include <gtest/gtest.h>

#include <random>
#include <utility>

using namespace orca;

namespace {
constexpr int kAccelerations = 5, kSize = 7;

/// Two tasks on dnu with partial priorities both ways: `general` (2 rows on
/// all of dnu) and `selection` (dnu[1..3], one row of weight 0).
struct TwoTasks {
    math::WeightedEuclidianNormFunction general, selection, regularisation;
    std::vector<optim::Segment> all{{0, kAccelerations}}, some{{1, 3}}, x{{0, kSize}};
    std::string name = "task";
    optim::Formulation formulation;

    TwoTasks(bool identity_flag, std::mt19937 rng)
    {
        std::normal_distribution<double> normal;
        general.resize(2, kAccelerations);
        for (Eigen::Index k = 0; k < general.E().size(); ++k)
            general.E().data()[k] = normal(rng);
        general.f() << normal(rng), normal(rng);
        general.setNormWeights(Eigen::Vector2d(1.5, 0.7));
        if (identity_flag) {
            selection.setIdentity(3);
        } else {
            selection.resize(3, 3);
            selection.E().setIdentity();
        }
        selection.f() << normal(rng), normal(rng), normal(rng);
        selection.setNormWeights(Eigen::Vector3d(2.0, 0.0, 0.5));
        regularisation.setIdentity(kSize);
        formulation.size = kSize;
        formulation.accelerations = kAccelerations;
        formulation.regularisation = {&regularisation, &x, 1e-6, 0, &name};
        formulation.tasks = {{&general, &all, 1.0, 0, &name}, {&selection, &some, 2.0, 0, &name}};
        formulation.priorities.resize(2, 2);
        formulation.priorities << 0.0, 0.3, // the selection above the general task, partly
            0.8, 0.0;                      // and the general task above it, more
    }
};

/// A task's view as dense rows on X, weighted, and its offset:
/// W^1/2 (E_S - K B_C) and W^1/2 (f + K b), the correction's part zero
/// without one.
std::pair<Eigen::MatrixXd, Eigen::VectorXd> denseView(const optim::WeightedRows& rows)
{
    const auto& norm = *rows.function;
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(norm.rows(), kSize);
    int offset = 0;
    for (const auto& segment : *rows.columns) {
        E.middleCols(segment.start, segment.size) = norm.E().middleCols(offset, segment.size);
        offset += segment.size;
    }
    Eigen::VectorXd f = norm.f();
    if (const auto* c = rows.correction) {
        const int k = c->rank;
        E.leftCols(c->B.cols()) -= c->K.leftCols(k) * c->B.topRows(k);
        f += c->K.leftCols(k) * c->b.head(k);
    }
    const Eigen::VectorXd sqrt_w = norm.getNormWeights().cwiseSqrt();
    return {sqrt_w.asDiagonal() * E, sqrt_w.cwiseProduct(f)};
}
} // namespace

TEST(GeneralizedProjectors, AnIdentityTaskSeesAndProjectsAsItsExplicitForm)
{
    std::mt19937 rng(11);
    TwoTasks flagged(true, rng), explicit_(false, rng);
    ASSERT_TRUE(flagged.selection.isIdentity());
    ASSERT_FALSE(explicit_.selection.isIdentity());
    optim::GeneralizedProjectors a, b;
    const auto& seen_flagged = a.project(flagged.formulation);
    const auto& seen_explicit = b.project(explicit_.formulation);
    ASSERT_EQ(seen_flagged.size(), 3u); // the regularisation, then each task's view
    ASSERT_EQ(seen_explicit.size(), 3u);
    // The identity task's view is a correction of its own rows; the explicit
    // one is dense.
    EXPECT_EQ(seen_flagged[2].function, &flagged.selection);
    ASSERT_NE(seen_flagged[2].correction, nullptr);
    EXPECT_GT(seen_flagged[2].correction->rank, 0);
    EXPECT_EQ(seen_explicit[2].correction, nullptr);
    for (std::size_t k = 1; k < 3; ++k) {
        const auto [E, f] = denseView(seen_flagged[k]);
        const auto [expected_E, expected_f] = denseView(seen_explicit[k]);
        EXPECT_LT((E - expected_E).cwiseAbs().maxCoeff(), 1e-12) << "task " << k;
        EXPECT_LT((f - expected_f).cwiseAbs().maxCoeff(), 1e-12) << "task " << k;
        EXPECT_EQ(seen_flagged[k].weight, seen_explicit[k].weight) << "task " << k;
    }
    // Each task is seen through a projector that is not the identity: its
    // view differs from its own rows W^1/2 E on dnu.
    const Eigen::MatrixXd general = flagged.general.getNormWeights().cwiseSqrt().asDiagonal() * flagged.general.E();
    Eigen::MatrixXd selection = Eigen::MatrixXd::Zero(3, kAccelerations);
    selection.middleCols(1, 3) = flagged.selection.getNormWeights().cwiseSqrt().asDiagonal().toDenseMatrix();
    EXPECT_GT((denseView(seen_flagged[1]).first.leftCols(kAccelerations) - general).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_GT((denseView(seen_flagged[2]).first.leftCols(kAccelerations) - selection).cwiseAbs().maxCoeff(), 1e-3);
}
