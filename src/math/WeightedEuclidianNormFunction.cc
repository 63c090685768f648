#include <orca/common/Error.h>
#include <orca/math/WeightedEuclidianNormFunction.h>

namespace orca::math {

void WeightedEuclidianNormFunction::resize(int rows, int cols)
{
    E_.setZero(rows, cols);
    f_.setZero(rows);
    // The layout of X changes when a wrench joins it: the norm weights the
    // user gave per row survive as long as the rows do.
    if (W_.size() != rows)
        W_.setOnes(rows);
    WE_.setZero(rows, cols);
    cost_current_ = false;
    hessian_.setZero(cols, cols);
    gradient_.setZero(cols);
}

void WeightedEuclidianNormFunction::setNormWeights(const Eigen::VectorXd& weights)
{
    if (weights.size() != W_.size())
        throw Error("WeightedEuclidianNormFunction: norm weights have size " + std::to_string(weights.size()) +
                    ", expected " + std::to_string(W_.size()) + " (one per row of E)");
    if (!weights.allFinite() || (weights.array() < 0.0).any())
        throw Error("WeightedEuclidianNormFunction: norm weights must be finite and non-negative");
    W_ = weights;
    cost_current_ = false;
}

void WeightedEuclidianNormFunction::setIdentity(int size)
{
    resize(size, size);
    E_.setIdentity();
    identity_ = true;
    cost_current_ = false;
}

void WeightedEuclidianNormFunction::refreshQuadraticCost() const
{
    if (cost_current_)
        return;
    cost_current_ = true;
    if (identity_) {
        hessian_.setZero();
        hessian_.diagonal() = W_;
        gradient_ = W_.cwiseProduct(f_);
        return;
    }
    WE_.noalias() = W_.asDiagonal() * E_;
    hessian_.noalias() = E_.transpose() * WE_;
    gradient_.noalias() = WE_.transpose() * f_;
}

double WeightedEuclidianNormFunction::evaluate(const Eigen::VectorXd& x) const
{
    const Eigen::VectorXd r = E_ * x + f_;
    return r.dot(W_.asDiagonal() * r);
}

} // namespace orca::math
