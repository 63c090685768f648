#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// A frame in contact does not accelerate:
///   J dnu + dJ nu = -Kd J nu
/// on the generalised acceleration (6 rows, world axes, m/s^2 and rad/s^2),
/// with J the frame's world-aligned Jacobian and Kd >= 0 an optional damping
/// of the residual velocity (1/s, 0 by default) that keeps a contact from
/// drifting when the measured state is not exactly at rest.
class ContactExistenceConditionConstraint : public GenericConstraint {
public:
    explicit ContactExistenceConditionConstraint(std::string name);

    void setContactFrame(const std::string& frame);
    const std::string& getContactFrame() const { return frame_; }
    int getContactFrameIndex() const { return frame_index_; }
    void setExistenceDamping(double kd);
    double getExistenceDamping() const { return kd_; }

    /// The rows at the robot's current state, written into a caller's block:
    /// C 6 x nv for the whole frame, or 3 x nv for its origin's linear
    /// acceleration only (a point contact's). How the contacts build their
    /// own rows. No allocation once the frame is resolved.
    /// `point`: the point held, fixed to the frame, in its axes from its origin.
    void computeRows(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub,
                     const Eigen::Vector3d& point = Eigen::Vector3d::Zero());
    /// Resolves the frame on the robot (throws orca::Error if unknown or
    /// unset), and sizes what computeRows needs.
    void resolveFrame();

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    std::string frame_;
    int frame_index_ = -1;
    double kd_ = 0.0;
    Eigen::MatrixXd jacobian_; ///< the frame's 6 x nv Jacobian, for the 3 linear rows
};

} // namespace orca::constraint
