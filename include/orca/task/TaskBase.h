#pragma once

#include <orca/formulation/ControlVariable.h>
#include <orca/formulation/ControlVariableMapping.h>
#include <orca/task/TaskState.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace orca::robot {
class RobotModel;
}

namespace orca::common {

/// What tasks and constraints share: a name, the robot and the layout of X
/// they are written on, the control variable (the columns of X they touch)
/// and the lifecycle.
///
/// Lifecycle: activate() moves Init/Deactivated to Activating, and the ramp
/// factor rises monotonically from 0 to 1 over the ramp duration (smoothstep,
/// so its rate is continuous too); deactivate() ramps it back to 0, then the
/// state becomes Deactivated. A ramp duration of 0 switches at once. An
/// activation that fails (an unknown frame, a missing servo) leaves the
/// object in Error, from which it can be activated again once mended.
///
/// Callbacks (none by default) run on the caller's thread: on activation
/// (activate() accepted), activated (the ramp reached 1), deactivation,
/// deactivated (the ramp reached 0), and around each cycle's computation
/// (compute begin and end, given the time and the period).
class TaskBase {
public:
    TaskBase(std::string name, optim::ControlVariable variable);
    virtual ~TaskBase();
    TaskBase(const TaskBase&) = delete;
    TaskBase& operator=(const TaskBase&) = delete;

    const std::string& getName() const { return name_; }
    optim::ControlVariable getControlVariable() const { return variable_; }

    /// Given by the controller when the object is added to it.
    void setRobotModel(std::shared_ptr<robot::RobotModel> robot);
    void setControlVariableMapping(std::shared_ptr<const optim::ControlVariableMapping> mapping);
    bool hasRobotModel() const { return robot_ != nullptr; }
    const std::shared_ptr<robot::RobotModel>& getRobotModel() const { return robot_; }
    robot::RobotModel& robot() const;
    const optim::ControlVariableMapping& mapping() const;

    /// Columns of X occupied by the control variable (one segment, or one per
    /// part of a Composite), and their total count.
    const std::vector<optim::Segment>& getSegments() const { return segments_; }
    int getVariableSize() const { return variable_size_; }
    /// The control variable's value in the full vector X (its segments, in
    /// order), into `value` (no allocation once sized).
    void gatherVariable(const Eigen::VectorXd& x, Eigen::VectorXd& value) const;

    /// For ControlVariable::Composite: the parts, in the column order of E / C.
    void setCompositeVariables(const std::vector<optim::ControlVariable>& parts);
    const std::vector<optim::ControlVariable>& getCompositeVariables() const { return composite_parts_; }
    /// The wrench of X used by ControlVariable::ExternalWrench.
    void setExternalWrenchIndex(int index);
    int getExternalWrenchIndex() const { return wrench_index_; }

    /// An object that owns an external wrench (a contact) gets one added to X
    /// when it joins a controller; the wrench acts at the origin of its frame
    /// (-1 until known) and enters the dynamics only while the object is active.
    virtual bool ownsExternalWrench() const { return false; }
    virtual int getExternalWrenchFrameIndex() const { return -1; }
    /// The owned wrench [force; torque] (world axes) of the last solution.
    virtual void setExternalWrenchSolution(const Eigen::Ref<const Eigen::VectorXd>&) {}
    /// False for an owner that transmits a force only (a point contact): the
    /// torque of its wrench does not enter the dynamics (the owner holds it at 0).
    virtual bool transmitsTorque() const { return true; }
    /// Where the wrench acts: a point fixed to its frame, in the frame's axes
    /// from its origin (the origin by default).
    virtual Eigen::Vector3d getExternalWrenchPoint() const { return Eigen::Vector3d::Zero(); }

    bool activate();
    bool deactivate();
    TaskState getState() const { return state_; }
    /// True while the object takes part in the problem (ramping or activated).
    bool isActive() const;
    void setRampDuration(double seconds);
    double getRampDuration() const { return ramp_duration_; }
    /// 0 when inactive, 1 when activated, in between while ramping.
    double getRampFactor() const { return ramp_factor_; }

    using Callback = std::function<void()>;
    using ComputeCallback = std::function<void(double current_time, double dt)>;
    void onActivationCallback(Callback callback) { on_activation_ = std::move(callback); }
    void onActivatedCallback(Callback callback) { on_activated_ = std::move(callback); }
    void onDeactivationCallback(Callback callback) { on_deactivation_ = std::move(callback); }
    void onDeactivatedCallback(Callback callback) { on_deactivated_ = std::move(callback); }
    void onComputeBeginCallback(ComputeCallback callback) { on_compute_begin_ = std::move(callback); }
    void onComputeEndCallback(ComputeCallback callback) { on_compute_end_ = std::move(callback); }

    /// One control cycle: advances the ramp by dt and recomputes the
    /// object's function at the robot's current state. No allocation.
    void update(double current_time, double dt);

    /// Re-reads sizes from the robot and the mapping (allocates). Called by
    /// the controller whenever the layout of X changes.
    void resize();

protected:
    /// Allocate everything the cycle needs; the sizes are known here.
    virtual void onResize() = 0;
    /// Resolve frames and read the state the task starts from.
    virtual void onActivation() {}
    /// Fill the function (E, f or C, bounds) at the current state.
    virtual void onUpdate(double current_time, double dt) = 0;

private:
    void computeSegments();
    void advanceRamp(double dt);
    void enter(TaskState state);

    std::string name_;
    optim::ControlVariable variable_;
    std::vector<optim::ControlVariable> composite_parts_;
    int wrench_index_ = -1;
    std::shared_ptr<robot::RobotModel> robot_;
    std::shared_ptr<const optim::ControlVariableMapping> mapping_;
    std::vector<optim::Segment> segments_;
    int variable_size_ = 0;

    TaskState state_ = TaskState::Init;
    double ramp_duration_ = 0.0;
    double ramp_elapsed_ = 0.0;
    double ramp_factor_ = 0.0;

    Callback on_activation_, on_activated_, on_deactivation_, on_deactivated_;
    ComputeCallback on_compute_begin_, on_compute_end_;
};

} // namespace orca::common
