#include <orca/runtime/SimulatedRobot.h>

#include <orca/common/Error.h>
#include <orca/controller/Controller.h>
#include <orca/robot/RobotModel.h>

#include <Eigen/Cholesky>


namespace orca::runtime {

struct SimulatedRobot::Dynamics {
    robot::RobotModel model{"simulated"};
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    Eigen::VectorXd rhs, ddq;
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
    dynamics_->rhs.setZero(n);
    dynamics_->ddq.setZero(n);
    dynamics_->model.setRobotState(q_, dq_);
    // Factorised once here, so that its buffers exist before the first step
    // (Eigen's sized LDLT constructor leaves its status unset, which a move
    // out of it then reads).
    dynamics_->ldlt.compute(dynamics_->model.getMassMatrix());
}

SimulatedRobot::~SimulatedRobot() = default;

bool SimulatedRobot::readState(robot::RobotModel& robot)
{
    robot.setRobotState(q_, dq_);
    return robot.isStateValid();
}

void SimulatedRobot::writeCommand(const optim::Controller& controller)
{
    auto& d = *dynamics_;
    const double dt = period_ / substeps_;
    for (int step = 0; step < substeps_; ++step) {
        controller.getDriveTorque(q_, dq_, tau_);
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
