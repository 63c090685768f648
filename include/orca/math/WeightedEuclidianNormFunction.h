#pragma once

#include <Eigen/Core>

namespace orca::math {

/// The affine residual r(x) = E x + f measured with a diagonal weighted norm:
///   || E x + f ||^2_W = x' (E' W E) x + 2 x' (E' W f) + f' W f,  W = diag(norm_weights)
/// A task fills E and f each cycle; the problem adds w * Hessian and
/// w * gradient to the QP (the constant term does not change the minimiser).
class WeightedEuclidianNormFunction {
public:
    /// E is rows x cols, f and the norm weights are rows long (weights 1).
    void resize(int rows, int cols);
    int rows() const { return static_cast<int>(E_.rows()); }
    int cols() const { return static_cast<int>(E_.cols()); }

    /// Writable E: the function no longer assumes E is the identity.
    Eigen::MatrixXd& E()
    {
        identity_ = false;
        cost_current_ = false;
        return E_;
    }
    Eigen::VectorXd& f()
    {
        cost_current_ = false;
        return f_;
    }
    const Eigen::MatrixXd& E() const { return E_; }
    const Eigen::VectorXd& f() const { return f_; }

    /// E = I (size x size), remembered so that E' W E = W costs nothing:
    /// regularisations on all of X would otherwise cost a size^3 product per cycle.
    void setIdentity(int size);
    bool isIdentity() const { return identity_; }

    /// Per-row weights of the norm (all 1 by default), non-negative.
    void setNormWeights(const Eigen::VectorXd& weights);
    const Eigen::VectorXd& getNormWeights() const { return W_; }

    /// Computes E' W E and E' W f from the current E, f (no allocation).
    void computeQuadraticCost() { refreshQuadraticCost(); }
    /// E or f changed (through a view kept from before): the getters
    /// recompute. The reduced problem the solver gets reads E and f
    /// themselves, so these products are only paid for when asked.
    void invalidateQuadraticCost() { cost_current_ = false; }
    const Eigen::MatrixXd& getHessian() const
    {
        refreshQuadraticCost();
        return hessian_;
    }
    const Eigen::VectorXd& getGradient() const
    {
        refreshQuadraticCost();
        return gradient_;
    }

    /// || E x + f ||^2_W at x.
    double evaluate(const Eigen::VectorXd& x) const;

private:
    Eigen::MatrixXd E_;
    Eigen::VectorXd f_;
    Eigen::VectorXd W_;
    void refreshQuadraticCost() const;

    bool identity_ = false;
    // The cost's products, computed on demand.
    mutable Eigen::MatrixXd WE_;
    mutable Eigen::MatrixXd hessian_;
    mutable Eigen::VectorXd gradient_;
    mutable bool cost_current_ = false;
};

} // namespace orca::math
