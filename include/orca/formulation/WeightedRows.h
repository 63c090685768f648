#pragma once

#include <orca/formulation/ControlVariableMapping.h>
#include <orca/math/WeightedEuclidianNormFunction.h>

#include <string>
#include <vector>

namespace orca::optim {

/// What a task gives the cost each cycle, as plain data:
///     w || E x_S + f ||^2_W
/// on the columns S of X (one or more segments, in the column order of E),
/// with w the task's weight times its ramp. The rows are views of the
/// matrices their writer keeps; they hold while it is not resized.
struct WeightedRows {
    const math::WeightedEuclidianNormFunction* function = nullptr; ///< E, f and W
    const std::vector<Segment>* columns = nullptr;                 ///< S
    double weight = 0.0;                                           ///< w
    int level = 0;                                                 ///< the priority level, 0 the highest
    const std::string* name = nullptr;                             ///< who wrote them, for messages

    int rows() const { return function->rows(); }
};

} // namespace orca::optim
