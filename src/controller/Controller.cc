#include <orca/common/Error.h>
#include <orca/constraint/DynamicsEquationConstraint.h>
#include <orca/constraint/FloatingBaseNotActuatedConstraint.h>
#include <orca/constraint/JointTorqueRateConstraint.h>
#include <orca/controller/Controller.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/RegularisationTask.h>

#include "controller/DriveCommand.h"
#include "controller/ObjectRegistry.h"
#include "controller/PairwisePriorities.h"
#include "controller/TorqueOutput.h"
#include "optim/QPAssembler.h"
#include "strategy/Strategy.h"

#include <cmath>
#include <limits>

namespace orca::optim {

namespace {
constexpr double kDefaultGlobalRegularisation = 1e-8;
constexpr double kTorqueRateLimitWeight = 1e4;
} // namespace

Controller::Controller(std::string name, std::shared_ptr<robot::RobotModel> robot, ResolutionStrategy strategy,
                       QPSolverImplType solver)
    : name_(std::move(name))
    , robot_(std::move(robot))
{
    if (!robot_ || !robot_->isInitialized())
        throw Error("Controller '" + name_ + "': the robot model must be loaded (loadModelFromFile) before "
                    "building a controller on it");
    strategy_ = Strategy::create(strategy, solver);
    priorities_ = std::make_unique<PairwisePriorities>();
    reference_ = std::make_unique<QPAssembler>();
    reference_->setReduction(false);
    mapping_ = std::make_shared<ControlVariableMapping>(robot_->getNrOfDegreesOfFreedom(), robot_->isFloatingBase());
    registry_ = std::make_unique<ObjectRegistry>(name_, robot_, mapping_);
    registry_->on_layout_changed = [this] {
        dynamics_->setExternalWrenchOwners({registry_->wrenchOwners().begin(), registry_->wrenchOwners().end()});
        solution_.setZero(mapping_->getTotalSize());
    };
    registry_->on_removed = [this](const common::TaskBase& object) { priorities_->forget(object); };

    dynamics_ = std::make_shared<constraint::DynamicsEquationConstraint>("DynamicsEquation");
    registry_->addConstraint(dynamics_, true);
    if (robot_->isFloatingBase())
        registry_->addConstraint(std::make_shared<constraint::FloatingBaseNotActuatedConstraint>(), true);
    global_regularisation_ = std::make_shared<task::RegularisationTask<ControlVariable::X>>("GlobalRegularisation");
    global_regularisation_->setWeight(kDefaultGlobalRegularisation);
    registry_->addTask(global_regularisation_, true);

    const int ndof = robot_->getNrOfDegreesOfFreedom();
    solution_.setZero(mapping_->getTotalSize());
    joint_torque_command_.setZero(ndof);
    joint_acceleration_command_.setZero(ndof);
    solution_torque_.setZero(ndof);
    previous_torque_.setZero(ndof);
    safe_command_.setZero(ndof);
    last_gravity_.setZero(ndof);
    output_ = std::make_unique<TorqueOutput>();
    output_->resize(name_, ndof, robot_->getJointTorqueMax());
    drive_ = std::make_unique<DriveCommand>();
    drive_->resize(name_, ndof, robot_->getJointPosMin(), robot_->getJointPosMax(), robot_->getJointVelMax(),
                   robot_->getJointTorqueMax());
}

Controller::~Controller() = default;

void Controller::addTask(std::shared_ptr<task::GenericTask> task) { registry_->addTask(std::move(task)); }

void Controller::addConstraint(std::shared_ptr<constraint::GenericConstraint> constraint)
{
    registry_->addConstraint(std::move(constraint));
}

std::shared_ptr<task::GenericTask> Controller::getTask(const std::string& name) const
{
    return registry_->getTask(name);
}

std::shared_ptr<constraint::GenericConstraint> Controller::getConstraint(const std::string& name) const
{
    return registry_->getConstraint(name);
}

void Controller::removeTask(const std::string& name) { registry_->removeTask(name); }
void Controller::removeConstraint(const std::string& name) { registry_->removeConstraint(name); }

const std::vector<std::shared_ptr<task::GenericTask>>& Controller::getTasks() const { return registry_->tasks(); }

const std::vector<std::shared_ptr<constraint::GenericConstraint>>& Controller::getConstraints() const
{
    return registry_->constraints();
}

void Controller::activateTasksAndConstraints() { registry_->activateAll(); }
void Controller::deactivateTasksAndConstraints() { registry_->deactivateAll(); }
bool Controller::tasksAndConstraintsDeactivated() const { return registry_->allDeactivated(); }

void Controller::setGlobalRegularisationWeight(double weight)
{
    global_regularisation_->setWeight(weight);
}

bool Controller::update(double current_time, double dt)
{
    bool solved = false;
    if (rate_limit_) {
        // Around the last command, in tau_j's terms (the gravity the command
        // leaves to the drives added back).
        if (output_->source() == CommandSource::NoCommand || !robot_->isStateValid()) {
            rate_limit_->clearPreviousTorque();
        } else {
            previous_torque_ = joint_torque_command_;
            if (remove_gravity_)
                previous_torque_ += robot_->getGeneralizedGravityTorques().tail(previous_torque_.size());
            rate_limit_->setPreviousTorque(previous_torque_, dt);
        }
    }
    if (!robot_->isStateValid()) {
        return_code_ = ReturnCode::InvalidInput;
        error_message_ = robot_->getStateError();
    } else {
        // Nothing escapes the control loop: a task that raises (a Python one,
        // or a user's C++ one) fails the cycle.
        try {
            solved = updateTasksAndSolve(current_time, dt);
        } catch (const std::exception& e) {
            return_code_ = ReturnCode::TaskFailure;
            error_message_ = e.what();
        }
    }
    // The command, whatever happened (see TorqueOutput).
    if (solved) {
        output_->fromSolution(solution_torque_, dt);
        last_gravity_ = robot_->getGeneralizedGravityTorques().tail(last_gravity_.size());
    } else
        output_->afterFailure(safeCommand(), dt);
    joint_torque_command_ = output_->command();
    drive_->update(robot_->getJointPos(), robot_->getJointVel(), joint_acceleration_command_, joint_torque_command_,
                   solved, dt);
    if (!solved || !on_update_end_)
        return solved;
    try {
        on_update_end_(current_time, dt);
    } catch (const std::exception& e) {
        return_code_ = ReturnCode::TaskFailure;
        error_message_ = e.what();
        return false;
    }
    return true;
}

const Eigen::VectorXd& Controller::safeCommand()
{
    const auto& policy = output_->getFallbackPolicy();
    const int n = static_cast<int>(safe_command_.size());
    if (robot_->isStateValid()) {
        last_gravity_ = robot_->getGeneralizedGravityTorques().tail(n);
        safe_command_ = last_gravity_ - policy.joint_damping * robot_->getGeneralizedVelocity().tail(n);
    } else {
        safe_command_ = last_gravity_; // no velocity to damp
    }
    if (remove_gravity_)
        safe_command_ -= last_gravity_;
    return safe_command_;
}

void Controller::setFallbackPolicy(const FallbackPolicy& policy) { output_->setFallbackPolicy(policy); }
const FallbackPolicy& Controller::getFallbackPolicy() const { return output_->getFallbackPolicy(); }
void Controller::setTorqueRateLimit(const Eigen::VectorXd& max_rate)
{
    output_->setRateLimit(max_rate); // checks it
    const Eigen::VectorXd& rate = output_->getRateLimit();
    if (!rate_limit_) {
        if (rate.size() == 0)
            return;
        rate_limit_ = std::make_shared<constraint::JointTorqueRateConstraint>("TorqueRateLimit");
        // Soft: held hard, it leaves no torque to brake before a position
        // limit (the Panda long run failed half its cycles); at 1e4 none
        // failed (docs/reliability.md).
        rate_limit_->makeSoft(kTorqueRateLimitWeight);
        registry_->addConstraint(rate_limit_, true);
        const auto state = dynamics_->getState();
        if (state == common::TaskState::Activating || state == common::TaskState::Activated)
            rate_limit_->activate();
    }
    const int ndof = robot_->getNrOfDegreesOfFreedom();
    rate_limit_->setMaximumRate(rate.size() > 0 ? rate
                                                : Eigen::VectorXd::Constant(ndof, std::numeric_limits<double>::infinity()));
}
const Eigen::VectorXd& Controller::getTorqueRateLimit() const { return output_->getRateLimit(); }
CommandSource Controller::getCommandSource() const { return output_->source(); }
void Controller::setCommandMode(CommandMode mode) { drive_->setMode(mode); }
CommandMode Controller::getCommandMode() const { return drive_->mode(); }
void Controller::setDriveGains(const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping)
{
    drive_->setGains(stiffness, damping);
}
const Eigen::VectorXd& Controller::getDriveStiffness() const { return drive_->stiffness(); }
const Eigen::VectorXd& Controller::getDriveDamping() const { return drive_->damping(); }
void Controller::setMaximumCommandStep(const Eigen::VectorXd& step) { drive_->setMaximumStep(step); }
const Eigen::VectorXd& Controller::getMaximumCommandStep() const { return drive_->maximumStep(); }
const Eigen::VectorXd& Controller::getJointPositionCommand() const { return drive_->position(); }
const Eigen::VectorXd& Controller::getJointVelocityCommand() const { return drive_->velocity(); }
const Eigen::VectorXd& Controller::getJointFeedforwardTorque() const { return drive_->feedforward(); }
void Controller::getDriveTorque(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                Eigen::Ref<Eigen::VectorXd> out) const
{
    drive_->driveTorque(q, dq, joint_torque_command_, out);
}

void Controller::setProblemReduction(bool reduce) { strategy_->setProblemReduction(reduce); }
bool Controller::getProblemReduction() const { return strategy_->getProblemReduction(); }
int Controller::getNumberOfSolvedLevels() const { return strategy_->solvedLevels(); }
const Problem& Controller::getSolvedProblem() const { return strategy_->solvedProblem(); }
const QPSolver& Controller::getSolver() const { return strategy_->solver(); }
QPSolver& Controller::getSolver() { return strategy_->solver(); }

const Problem& Controller::getProblem() const
{
    if (!reference_current_) {
        std::vector<WeightedRows> cost{formulation_.regularisation};
        formulation_.appendTasks(cost);
        reference_->build(formulation_.size, cost, formulation_.constraints);
        reference_current_ = true;
    }
    return reference_->problem();
}

const task::GenericTask& Controller::prioritisedTask(const std::string& name) const
{
    if (strategy_->type() != ResolutionStrategy::Generalized)
        throw Error("Controller '" + name_ + "': pairwise task priorities are for the Generalized resolution "
                    "strategy; this controller's is " + toString(strategy_->type()) + " (use setPriorityLevel)");
    const auto task = getTask(name);
    if (task == global_regularisation_)
        throw Error("Controller '" + name_ + "': the global regularisation has no priority");
    return *task;
}

void Controller::setTaskPriority(const std::string& higher, const std::string& lower, double value,
                                 double transition_duration)
{
    const auto& above = prioritisedTask(higher);
    const auto& below = prioritisedTask(lower);
    if (&above == &below)
        throw Error("Controller '" + name_ + "': a priority of task '" + higher + "' over itself");
    if (!(value >= 0.0 && value <= 1.0))
        throw Error("Controller '" + name_ + "': priority of '" + higher + "' over '" + lower + "' is " +
                    std::to_string(value) + ": expected a value in [0, 1]");
    if (!(transition_duration >= 0.0) || !std::isfinite(transition_duration))
        throw Error("Controller '" + name_ + "': priority transition duration " +
                    std::to_string(transition_duration) + ": expected a finite value >= 0 (seconds)");
    priorities_->set(above, below, value, transition_duration);
}

double Controller::getTaskPriority(const std::string& higher, const std::string& lower) const
{
    return priorities_->get(prioritisedTask(higher), prioritisedTask(lower));
}

void Controller::exchangeTaskPriorities(const std::string& a, const std::string& b, double transition_duration)
{
    const double a_over_b = getTaskPriority(a, b);
    const double b_over_a = getTaskPriority(b, a);
    setTaskPriority(a, b, b_over_a, transition_duration);
    setTaskPriority(b, a, a_over_b, transition_duration);
}

bool Controller::priorityTransitionInProgress() const { return priorities_->inTransition(); }

void Controller::gatherFormulation()
{
    formulation_.clear();
    formulation_.size = mapping_->getTotalSize();
    formulation_.accelerations = mapping_->getSize(ControlVariable::GeneralisedAcceleration);
    formulation_.regularisation = global_regularisation_->rows();
    for (const auto* task : active_tasks_)
        formulation_.tasks.push_back(task->rows());
    for (const auto* constraint : active_constraints_)
        formulation_.constraints.push_back(constraint->rows());
    if (strategy_->type() != ResolutionStrategy::Generalized)
        return;
    // How strictly each task is above each other, taken in with its ramp.
    const auto n = static_cast<Eigen::Index>(active_tasks_.size());
    formulation_.priorities.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto& above = *active_tasks_[j];
            formulation_.priorities(i, j) = i == j ? 0.0 : priorities_->get(above, *active_tasks_[i]) * above.getRampFactor();
        }
}

void Controller::diagnoseFailure()
{
    // A NaN or an infinity from a task or a constraint is named: the solver
    // may have taken it for infeasibility.
    if (formulation_.findNonFinite(error_message_)) {
        return_code_ = ReturnCode::InvalidInput;
        return;
    }
    error_message_ = return_code_ == ReturnCode::InvalidInput ? strategy_->error() : std::string();
}

bool Controller::updateTasksAndSolve(double current_time, double dt)
{
    registry_->removeDeactivated();
    if (on_update_begin_)
        on_update_begin_(current_time, dt);
    active_tasks_.clear();
    for (auto& task : registry_->tasks()) {
        if (!task->isActive())
            continue;
        task->update(current_time, dt);
        if (task != global_regularisation_)
            active_tasks_.push_back(task.get());
    }
    active_constraints_.clear();
    for (auto& constraint : registry_->constraints()) {
        if (!constraint->isActive())
            continue;
        constraint->update(current_time, dt);
        active_constraints_.push_back(constraint.get());
    }
    priorities_->advance(dt);
    gatherFormulation();
    reference_current_ = false;

    return_code_ = strategy_->solve(formulation_, solution_);
    if (return_code_ != ReturnCode::Success) {
        diagnoseFailure();
        return false;
    }
    for (auto* constraint : active_constraints_)
        if (constraint->isSoft())
            constraint->updateViolation(solution_);

    const auto& x = solution_;
    const auto torque = mapping_->getSegment(ControlVariable::JointTorque);
    const auto acceleration = mapping_->getSegment(ControlVariable::JointAcceleration);
    for (auto* owner : registry_->wrenchOwners())
        owner->setExternalWrenchSolution(
            x.segment(mapping_->getIndex(ControlVariable::ExternalWrench, owner->getExternalWrenchIndex()), 6));
    solution_torque_ = x.segment(torque.start, torque.size);
    joint_acceleration_command_ = x.segment(acceleration.start, acceleration.size);
    if (remove_gravity_)
        solution_torque_ -= robot_->getGeneralizedGravityTorques().tail(torque.size);
    return true;
}

} // namespace orca::optim
