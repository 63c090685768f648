#pragma once

#include <string>

namespace orca::optim {

/// The parts of the optimisation vector
///   X = [ dnu_fb (6) ; dnu_j (ndof) ; tau_fb (6) ; tau_j (ndof) ; w_0 (6) ... w_n (6) ]
/// a task or a constraint can be written on.
enum class ControlVariable {
    X,                        ///< the whole vector
    GeneralisedAcceleration,  ///< [dnu_fb ; dnu_j]
    FloatingBaseAcceleration, ///< dnu_fb (size 0 on a fixed base)
    JointAcceleration,        ///< dnu_j
    GeneralisedTorque,        ///< [tau_fb ; tau_j]
    FloatingBaseWrench,       ///< tau_fb (size 0 on a fixed base)
    JointTorque,              ///< tau_j
    ExternalWrench,           ///< one w_i, the one owned by the task or contact
    ExternalWrenches,         ///< [w_0 ; ... ; w_n]
    Composite,                ///< several of the above, concatenated in a given order
    None                      ///< nothing (size 0)
};

/// "JointAcceleration" for ControlVariable::JointAcceleration, and so on.
const char* toString(ControlVariable variable);

} // namespace orca::optim
