#pragma once

#include <orca/constraint/ViableJointLimitConstraint.h>

namespace orca::constraint {

/// Joint position limits q_min <= q <= q_max (the URDF's by default) as
/// bounds on this cycle's joint accelerations that keep the joint able to
/// stop before its limit: the viability condition of discrete-time
/// acceleration control (A. Del Prete, "Joint position and velocity bounds in
/// discrete-time acceleration/torque control of robot manipulators", IEEE
/// RA-L 2018), here for one control period dt of constant acceleration ddq:
///   qdot+ = qdot + dt ddq,   q+ = q + dt qdot+
/// (semi-implicit Euler; the trapezoidal update gives the same bounds to
/// O(dt^2)). The next state must be one from which braking at the capacity A
/// stops within the limit:  qdot+^2 <= 2 A (q_max - q+)  when qdot+ > 0.
/// That is a quadratic inequality in ddq whose discriminant simplifies to
///   ddq <= ( -(qdot + A dt) + sqrt(A^2 dt^2 + 2 A (q_max - q)) ) / dt
/// and, symmetrically,
///   ddq >= ( -qdot + A dt - sqrt(A^2 dt^2 + 2 A (q - q_min)) ) / dt.
/// It implies q+ <= q_max, and braking at A keeps it satisfied (the set of
/// viable states is invariant), so with position, velocity and acceleration
/// limits the QP stays feasible from every viable state. Outside that set
/// (e.g. at the limit moving outward faster than sqrt(2 A margin)) see
/// ViableJointLimitConstraint: the bound is then the full braking -A.
class JointPositionLimitConstraint : public ViableJointLimitConstraint {
public:
    explicit JointPositionLimitConstraint(std::string name);

protected:
    void defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const override;
    void accelerationInterval(double q, double qdot, double min, double max, double A, double dt, double& lower,
                              double& upper) const override;
};

} // namespace orca::constraint
