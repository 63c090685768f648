#pragma once

#include <orca/controller/CommandMode.h>
#include <orca/controller/FallbackPolicy.h>
#include <orca/formulation/ControlVariableMapping.h>
#include <orca/formulation/Formulation.h>
#include <orca/optim/Problem.h>
#include <orca/optim/QPSolver.h>
#include <orca/optim/QPSolverImplType.h>
#include <orca/optim/ReturnCode.h>
#include <orca/strategy/ResolutionStrategy.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace orca::robot {
class RobotModel;
}
namespace orca::task {
class GenericTask;
}
namespace orca::constraint {
class GenericConstraint;
class DynamicsEquationConstraint;
class JointTorqueRateConstraint;
}

namespace orca::optim {

class ObjectRegistry;
class Strategy;
class QPAssembler;
class PairwisePriorities;
class TorqueOutput;
class DriveCommand;

/// The whole-body controller. Each update(t, dt) reads the robot's state,
/// updates every active task and constraint, assembles the QP on
///   X = [ dnu_fb ; dnu_j ; tau_fb ; tau_j ; w_0 ... w_n ]
/// solves it and extracts the joint torque command tau_j (minus the gravity
/// torques when removeGravityTorquesFromSolution(true), for robots whose
/// drives already compensate gravity).
///
/// The dynamics equation (constraint "DynamicsEquation"), on a floating base
/// tau_fb = 0 (constraint "FloatingBaseNotActuated"), and a global
/// regularisation (task "GlobalRegularisation", weight 1e-8 on X, so the QP
/// is strictly convex) are always present.
/// The default backend is eiquadprog: on the benchmark (README) it is the
/// fastest on both scenarios and allocates nothing per cycle.
///
/// Each cycle (update) reads in this order: the robot's state, the servos
/// and the active tasks and constraints, which write their rows; the rows
/// gathered into one Formulation; the resolution strategy's QPs
/// (src/strategy/); the output stage (src/controller/TorqueOutput.h).
///
/// With ResolutionStrategy::MultiLevelWeighted the tasks are grouped by
/// priority level (GenericTask::setPriorityLevel, 0 the highest) and solved
/// as a cascade of QPs, highest level first, each holding the levels above
/// at their optimum (src/strategy/MultiLevelWeighted.h). A task meant only to
/// regularise belongs to the lowest level: held, it would leave nothing to
/// the levels below.
///
/// With ResolutionStrategy::Generalized every ordered pair of tasks on the
/// accelerations has a priority in [0, 1] (setTaskPriority; by default 1
/// where the priority levels say so, else 0) that may change over a
/// transition: one weighted QP, each task seeing the accelerations through
/// its generalized projector (generalized hierarchical control; see
/// src/strategy/GeneralizedProjectors.h). Priorities 1 give the higher tasks
/// the result they have alone and the lower ones their null space,
/// priorities 0 the weighted sum of OneLevelWeighted.
class Controller {
public:
    Controller(std::string name, std::shared_ptr<robot::RobotModel> robot,
               ResolutionStrategy strategy = ResolutionStrategy::OneLevelWeighted,
               QPSolverImplType solver = QPSolverImplType::eiquadprog);
    ~Controller();
    Controller(const Controller&) = delete;
    Controller& operator=(const Controller&) = delete;

    const std::string& getName() const { return name_; }
    std::shared_ptr<robot::RobotModel> getRobotModel() const { return robot_; }
    const ControlVariableMapping& getControlVariableMapping() const { return *mapping_; }

    template <class Task>
    std::shared_ptr<Task> addTask(const std::string& name)
    {
        auto task = std::make_shared<Task>(name);
        addTask(task);
        return task;
    }
    template <class Constraint>
    std::shared_ptr<Constraint> addConstraint(const std::string& name)
    {
        auto constraint = std::make_shared<Constraint>(name);
        addConstraint(constraint);
        return constraint;
    }
    /// Names are unique among tasks and among constraints (orca::Error otherwise).
    void addTask(std::shared_ptr<task::GenericTask> task);
    void addConstraint(std::shared_ptr<constraint::GenericConstraint> constraint);
    std::shared_ptr<task::GenericTask> getTask(const std::string& name) const;
    std::shared_ptr<constraint::GenericConstraint> getConstraint(const std::string& name) const;
    /// An active object is first deactivated: it leaves the controller at the
    /// end of its ramp (within update), so the command stays continuous.
    /// Until then getTask / getConstraint still find it, and activating it
    /// again cancels the removal.
    void removeTask(const std::string& name);
    void removeConstraint(const std::string& name);
    const std::vector<std::shared_ptr<task::GenericTask>>& getTasks() const;
    const std::vector<std::shared_ptr<constraint::GenericConstraint>>& getConstraints() const;

    void activateTasksAndConstraints();
    /// Deactivates the user's tasks and constraints (with their ramps); the
    /// dynamics equation and the global regularisation stay.
    void deactivateTasksAndConstraints();
    bool tasksAndConstraintsDeactivated() const;

    void setGlobalRegularisationWeight(double weight);

    /// Called by update with (current_time, dt): at its start, before any task
    /// is computed (the place to set references), and after the solve.
    using UpdateCallback = std::function<void(double current_time, double dt)>;
    void onUpdateBeginCallback(UpdateCallback callback) { on_update_begin_ = std::move(callback); }
    void onUpdateEndCallback(UpdateCallback callback) { on_update_end_ = std::move(callback); }

    /// One control cycle at the robot's current state. Never throws: on
    /// failure it returns false, getReturnCode() says why and the command
    /// follows the fallback policy (the last valid one held, then the safe
    /// command). Either way the command is finite, rate limited if a rate
    /// limit is set, and within the robot's torque limits (the URDF's
    /// efforts; a joint without one is not clamped).
    bool update(double current_time, double dt);
    /// orca::Error for a negative hold count or a negative or non-finite damping.
    void setFallbackPolicy(const FallbackPolicy& policy);
    const FallbackPolicy& getFallbackPolicy() const;
    /// The most each joint torque may change per second (N.m/s), applied to
    /// every command after the first; +inf for none on a joint, an empty
    /// vector for none at all. orca::Error for a wrong size or a value <= 0.
    /// The QP knows it: a constraint "TorqueRateLimit" (JointTorqueRateConstraint,
    /// soft with the weight 1e4; getConstraint("TorqueRateLimit") to change
    /// the weight or make it hard) keeps tau_j within rate x dt of the last
    /// command, so the solution keeps its other limits too; the output stage
    /// limits the command again (the fallback's command after a failure).
    void setTorqueRateLimit(const Eigen::VectorXd& max_rate);
    const Eigen::VectorXd& getTorqueRateLimit() const;
    /// Where the current command came from.
    CommandSource getCommandSource() const;
    bool solutionFound() const { return return_code_ == ReturnCode::Success; }
    ReturnCode getReturnCode() const { return return_code_; }
    /// With ReturnCode::TaskFailure, what the failing task or constraint raised;
    /// with InvalidInput, why the state was refused or which object gave a NaN.
    const std::string& getErrorMessage() const { return error_message_; }

    /// What the drives get (see CommandMode; Torque by default). A new mode
    /// starts from the measured state at the next update.
    void setCommandMode(CommandMode mode);
    CommandMode getCommandMode() const;
    /// The drives' stiffness kp and damping kd per joint (JointImpedance; the
    /// simulation's servos take them in the position and velocity modes).
    /// orca::Error unless ndof finite values >= 0 each (zero by default).
    void setDriveGains(const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping);
    const Eigen::VectorXd& getDriveStiffness() const;
    const Eigen::VectorXd& getDriveDamping() const;
    /// The most the position (JointPosition) or velocity (JointVelocity)
    /// command moves per cycle; +inf for none (the default). orca::Error for a
    /// wrong size or a value <= 0.
    void setMaximumCommandStep(const Eigen::VectorXd& step);
    const Eigen::VectorXd& getMaximumCommandStep() const;
    /// The commands of the last update in the current mode: q_des, dq_des and
    /// tau_ff (JointImpedance: the drive applies getJointTorqueCommand() at the
    /// measured state; Torque: tau_ff is the torque command).
    const Eigen::VectorXd& getJointPositionCommand() const;
    const Eigen::VectorXd& getJointVelocityCommand() const;
    const Eigen::VectorXd& getJointFeedforwardTorque() const;
    /// The torque the drives apply at the state (q, dq) under the last
    /// commands, by mode: the torque command, the impedance law, a position
    /// or velocity servo with the drive gains; within the torque limits. What
    /// a simulation of the drives applies between two updates (ndof entries each).
    void getDriveTorque(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::Ref<Eigen::VectorXd> out) const;

    const Eigen::VectorXd& getSolution() const { return solution_; }
    const Eigen::VectorXd& getJointTorqueCommand() const { return joint_torque_command_; }
    const Eigen::VectorXd& getJointAccelerationCommand() const { return joint_acceleration_command_; }
    void removeGravityTorquesFromSolution(bool remove) { remove_gravity_ = remove; }

    /// The problem on the full X, as the tasks and constraints write it at
    /// the last update (assembled on demand when the solver got the reduced one).
    const Problem& getProblem() const;
    /// The problem the solver gets: by default the equalities are eliminated
    /// first (the torques from the dynamics, then the rest by a partition of
    /// the variables; see src/optim/QPAssembler.h), which gives the same solution
    /// on far fewer variables. False gives the solver the full problem.
    void setProblemReduction(bool reduce);
    bool getProblemReduction() const;
    const Problem& getSolvedProblem() const;
    const QPSolver& getSolver() const;
    /// The backend, for its tolerance and budgets (with several priority
    /// levels, each level's solver takes them from this one; each solve has
    /// the time budget).
    QPSolver& getSolver();
    /// The number of QPs the last update solved (its priority levels).
    int getNumberOfSolvedLevels() const;

    /// Generalized: how strictly task `higher` is above task `lower`, in
    /// [0, 1] (1: `lower` acts only where it leaves `higher` as it would be
    /// alone; 0: no priority between them, weighted together). Reached from
    /// the current value over `transition_duration` seconds of updates along
    /// (1 - cos(pi s)) / 2, so the torque command stays continuous.
    /// orca::Error for another strategy, an unknown task, the same task
    /// twice, a value outside [0, 1] or a negative duration.
    void setTaskPriority(const std::string& higher, const std::string& lower, double value,
                         double transition_duration = 0.0);
    /// The current value (during a transition, where it has reached).
    double getTaskPriority(const std::string& higher, const std::string& lower) const;
    /// Swaps the priorities of a over b and of b over a (their current
    /// values), over the duration.
    void exchangeTaskPriorities(const std::string& a, const std::string& b, double transition_duration);
    bool priorityTransitionInProgress() const;

private:
    /// The task named, for the pairwise priorities (checks the strategy).
    const task::GenericTask& prioritisedTask(const std::string& name) const;

    /// The cycle, from the objects' update to the solution's torques.
    bool updateTasksAndSolve(double current_time, double dt);
    /// The active objects' rows into formulation_.
    void gatherFormulation();
    /// After a failed solve: why, in getErrorMessage().
    void diagnoseFailure();
    /// g(q) - D dq (without g when removing gravity), at the last valid state.
    const Eigen::VectorXd& safeCommand();

    std::string name_;
    std::shared_ptr<robot::RobotModel> robot_;
    std::shared_ptr<ControlVariableMapping> mapping_;

    std::unique_ptr<ObjectRegistry> registry_;
    std::shared_ptr<task::GenericTask> global_regularisation_;
    std::shared_ptr<constraint::DynamicsEquationConstraint> dynamics_;
    std::shared_ptr<constraint::JointTorqueRateConstraint> rate_limit_; ///< once a rate limit is set
    /// This cycle's active tasks (but the regularisation), in the order of
    /// formulation_.tasks, and constraints.
    std::vector<task::GenericTask*> active_tasks_;
    std::vector<constraint::GenericConstraint*> active_constraints_;

    Formulation formulation_;
    std::unique_ptr<Strategy> strategy_;
    std::unique_ptr<PairwisePriorities> priorities_;
    /// getProblem()'s QP on X, assembled on demand.
    mutable std::unique_ptr<QPAssembler> reference_;
    mutable bool reference_current_ = false;

    std::unique_ptr<TorqueOutput> output_;
    std::unique_ptr<DriveCommand> drive_;
    Eigen::VectorXd solution_;
    Eigen::VectorXd solution_torque_; ///< this cycle's, before the output stage
    Eigen::VectorXd previous_torque_; ///< the rate limit's centre
    Eigen::VectorXd joint_torque_command_;
    Eigen::VectorXd joint_acceleration_command_;
    Eigen::VectorXd safe_command_, last_gravity_;
    bool remove_gravity_ = false;
    UpdateCallback on_update_begin_, on_update_end_;
    ReturnCode return_code_ = ReturnCode::NotSolvedYet;
    std::string error_message_;
};

} // namespace orca::optim
