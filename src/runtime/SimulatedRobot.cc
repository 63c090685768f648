#include <orca/runtime/SimulatedRobot.h>

#include <orca/common/Error.h>
#include <orca/controller/Controller.h>
#include <orca/robot/RobotModel.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace orca::runtime {

struct SimulatedRobot::Dynamics {
    robot::RobotModel model{"simulated"};
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    Eigen::VectorXd rhs, ddq, torque_max;
};

SimulatedRobot::SimulatedRobot(const std::string& urdf_url, const Eigen::VectorXd& joint_pos, double period,
                               int substeps)
    : dynamics_(std::make_unique<Dynamics>())
    , period_(period)
    , substeps_(substeps)
{
    dynamics_->model.loadModelFromFile(urdf_url);
    const int n = dynamics_->model.getNrOfDegreesOfFreedom();
    if (joint_pos.size() != n || !joint_pos.allFinite())
        throw Error("SimulatedRobot: the initial joint positions must be " + std::to_string(n) +
                    " finite values, got " + std::to_string(joint_pos.size()));
    if (!(period > 0.0) || substeps < 1)
        throw Error("SimulatedRobot: expected a period > 0 s and substeps >= 1");
    q_ = joint_pos;
    dq_.setZero(n);
    tau_.setZero(n);
    dynamics_->ldlt = Eigen::LDLT<Eigen::MatrixXd>(n);
    dynamics_->rhs.setZero(n);
    dynamics_->ddq.setZero(n);
    dynamics_->torque_max = dynamics_->model.getJointTorqueMax();
    dynamics_->model.setRobotState(q_, dq_);
}

SimulatedRobot::~SimulatedRobot() = default;

bool SimulatedRobot::readState(robot::RobotModel& robot)
{
    robot.setRobotState(q_, dq_);
    return robot.isStateValid();
}

void SimulatedRobot::writeCommand(const optim::Controller& controller)
{
    using optim::CommandMode;
    auto& d = *dynamics_;
    const CommandMode mode = controller.getCommandMode();
    const Eigen::VectorXd& kp = controller.getDriveStiffness();
    const Eigen::VectorXd& kd = controller.getDriveDamping();
    const Eigen::VectorXd& q_des = controller.getJointPositionCommand();
    const Eigen::VectorXd& dq_des = controller.getJointVelocityCommand();
    const double dt = period_ / substeps_;
    for (int step = 0; step < substeps_; ++step) {
        for (Eigen::Index i = 0; i < q_.size(); ++i) {
            double torque = 0.0;
            switch (mode) {
            case CommandMode::Torque: torque = controller.getJointTorqueCommand()[i]; break;
            case CommandMode::JointImpedance:
                torque = kp[i] * (q_des[i] - q_[i]) + kd[i] * (dq_des[i] - dq_[i]) +
                         controller.getJointFeedforwardTorque()[i];
                break;
            case CommandMode::JointPosition: torque = kp[i] * (q_des[i] - q_[i]) + kd[i] * (dq_des[i] - dq_[i]); break;
            case CommandMode::JointVelocity: torque = kd[i] * (dq_des[i] - dq_[i]); break;
            }
            const double limit = d.torque_max[i] > 0.0 ? d.torque_max[i] : std::numeric_limits<double>::infinity();
            tau_[i] = std::clamp(torque, -limit, limit);
        }
        // M ddq = tau - (C + G), semi-implicit Euler.
        d.model.setRobotState(q_, dq_);
        d.ldlt.compute(d.model.getMassMatrix());
        d.rhs = tau_ - d.model.getGeneralizedBiasForces();
        d.ddq = d.ldlt.solve(d.rhs);
        dq_ += dt * d.ddq;
        q_ += dt * dq_;
    }
}

} // namespace orca::runtime
