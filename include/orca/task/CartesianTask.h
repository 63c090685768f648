#pragma once

#include <orca/common/CartesianAccelerationPID.h>
#include <orca/task/GenericTask.h>

#include <memory>

namespace orca::task {

/// Tracks a desired acceleration of a frame given by its servo controller:
///   min || J dnu + dJ nu - a_des ||^2,   i.e. E = J, f = dJ nu - a_des
/// on the generalised acceleration, with J the frame's world-aligned
/// Jacobian (6 x nv) and a_des = servo->computeCommand() (m/s^2, rad/s^2).
class CartesianTask : public GenericTask {
public:
    explicit CartesianTask(std::string name);

    void setServoController(std::shared_ptr<common::CartesianAccelerationPID> servo);
    std::shared_ptr<common::CartesianAccelerationPID> servoController() const { return servo_; }

    /// The GenericTask keys and `servo:` (see CartesianAccelerationPID::configure).
    void configure(const common::ConfigurationNode& node) override;

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateAffineFunction(double current_time, double dt) override;

private:
    void attachServo();

    std::shared_ptr<common::CartesianAccelerationPID> servo_;
};

} // namespace orca::task
