#pragma once

#include <orca/constraint/FrictionContact.h>

#include <string>

namespace orca::constraint {

/// A surface contact at a frame (a sole): the frame does not accelerate
/// (6 existence rows), the force stays in the friction pyramid within its
/// normal bounds (see FrictionContact), and the centre of pressure stays in
/// the sole rectangle [x_min, x_max] x [y_min, y_max] of the frame:
///   x_min f_z <= -tau_y <= x_max f_z,  y_min f_z <= tau_x <= y_max f_z
/// (f and tau in the frame's axes; an infinite side leaves it open).
class Contact : public FrictionContact {
public:
    explicit Contact(std::string name);

    void setContactRectangle(double x_min, double x_max, double y_min, double y_max);
    /// [x_min, x_max, y_min, y_max] in the contact frame (infinite sides: no rectangle set).
    Eigen::Vector4d getContactRectangle() const { return {x_min_, x_max_, y_min_, y_max_}; }

protected:
    void updateKindRows() override;

private:
    double x_min_, x_max_, y_min_, y_max_;
};

} // namespace orca::constraint
