#pragma once

#include <orca/task/GenericTask.h>

#include <Eigen/Core>

namespace orca::task {

/// Joint torques close to a desired value:  min || tau_j - tau_des ||^2,
/// E = I, f = -tau_des on the joint torques (N.m or N; zero by default).
class JointTorqueTask : public GenericTask {
public:
    explicit JointTorqueTask(std::string name);

    /// One entry per degree of freedom.
    void setDesired(const Eigen::VectorXd& torque);
    const Eigen::VectorXd& getDesired() const { return torque_des_; }

protected:
    void onResize() override;
    void onUpdateAffineFunction(double, double) override;

private:
    Eigen::VectorXd torque_des_;
};

} // namespace orca::task
