#include "robot/MimicReduction.h"

#include <utility>

namespace orca::robot {

MimicReduction::MimicReduction(std::unique_ptr<RigidBodyDynamics> extended, std::vector<int> column_of,
                               std::vector<double> factor, int nv)
    : RigidBodyDynamics(nv)
    , extended_(std::move(extended))
    , column_of_(std::move(column_of))
    , factor_(std::move(factor))
    , v_extended_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(column_of_.size())))
    , J_extended_(6, static_cast<Eigen::Index>(column_of_.size()))
{
}

void MimicReduction::reduceForces(const Eigen::VectorXd& in, Eigen::VectorXd& out) const
{
    out.setZero();
    for (std::size_t e = 0; e < column_of_.size(); ++e)
        out[column_of_[e]] += factor_[e] * in[static_cast<Eigen::Index>(e)];
}

template <class In, class Out>
void MimicReduction::reduceColumns(const In& in, Out& out) const
{
    for (Eigen::Index col = 0; col < out.cols(); ++col)
        out.col(col).setZero();
    for (std::size_t e = 0; e < column_of_.size(); ++e)
        out.col(column_of_[e]) += factor_[e] * in.col(static_cast<Eigen::Index>(e));
}

void MimicReduction::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& gravity)
{
    for (std::size_t e = 0; e < column_of_.size(); ++e)
        v_extended_[static_cast<Eigen::Index>(e)] = factor_[e] * v[column_of_[e]];
    extended_->compute(q, v_extended_, gravity);
    // M = G' M_ext G: the rows, then the columns, each folded into its dof's.
    const Eigen::MatrixXd& M_extended = extended_->massMatrix();
    M_.setZero();
    for (std::size_t r = 0; r < column_of_.size(); ++r)
        for (std::size_t c = 0; c < column_of_.size(); ++c)
            M_(column_of_[r], column_of_[c]) += factor_[r] * factor_[c] * M_extended(r, c);
    reduceForces(extended_->biasForces(), bias_);
    reduceForces(extended_->gravityTorques(), gravity_torques_);
    com_ = extended_->centerOfMass();
}

void MimicReduction::computeCentroidal(const Eigen::VectorXd&, const Eigen::Vector3d& gravity, Centroidal& out) const
{
    extended_->computeCentroidal(v_extended_, gravity, centroidal_extended_);
    out.Ag.resize(6, M_.cols());
    reduceColumns(centroidal_extended_.Ag, out.Ag);
    out.momentum = centroidal_extended_.momentum;
    out.bias_rate = centroidal_extended_.bias_rate;
}

void MimicReduction::frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const
{
    extended_->frameJacobian(joint, point, J_extended_);
    reduceColumns(J_extended_, J);
}

} // namespace orca::robot
