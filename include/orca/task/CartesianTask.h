#pragma once

#include <orca/servo/CartesianAccelerationPID.h>
#include <orca/task/GenericTask.h>

#include <memory>
#include <vector>

namespace orca::task {

/// Tracks a desired acceleration of a frame given by its servo controller:
///   min || J dnu + dJ nu - a_des ||^2,   i.e. E = J, f = dJ nu - a_des
/// on the generalised acceleration, with J the frame's world-aligned
/// Jacobian (6 x nv) and a_des = servo->computeCommand() (m/s^2, rad/s^2).
/// A selection keeps only some of the six axes (world-aligned [x y z rx ry
/// rz]): E and f then hold the selected rows, e.g. orientation only.
class CartesianTask : public GenericTask {
public:
    explicit CartesianTask(std::string name);

    void setServoController(std::shared_ptr<common::CartesianAccelerationPID> servo);
    std::shared_ptr<common::CartesianAccelerationPID> servoController() const { return servo_; }
    /// One entry per axis [x y z rx ry rz], 1 to keep it, 0 to leave it free.
    void setSelection(const math::Vector6d& selection);
    const math::Vector6d& getSelection() const { return selection_; }

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateAffineFunction(double current_time, double dt) override;

private:
    void attachServo();

    std::shared_ptr<common::CartesianAccelerationPID> servo_;
    math::Vector6d selection_ = math::Vector6d::Ones();
    std::vector<int> selected_rows_{0, 1, 2, 3, 4, 5};
    Eigen::MatrixXd J_; ///< all six rows, when some are not selected
};

} // namespace orca::task
