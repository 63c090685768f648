#pragma once

#include <stdexcept>
#include <string>

namespace orca {

/// A configuration-time mistake (bad URDF, unknown frame, wrong vector size,
/// unknown name). The message names the object, what was found and what was
/// expected. Nothing in the control loop throws it.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace orca
