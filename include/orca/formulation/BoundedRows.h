#pragma once

#include <orca/formulation/ControlVariableMapping.h>
#include <orca/math/ConstraintFunction.h>

#include <string>
#include <vector>

namespace orca::optim {

/// Rows that give some columns of X outright: rows [first_row, first_row +
/// columns.size) of a constraint read  X[columns] + (terms in the other,
/// non-determined columns) = b,  i.e. their matrix is the identity on
/// `columns` (the joint rows of the dynamics give tau_j). The reduction
/// substitutes them instead of solving for them; it checks that they are
/// equalities with the identity there, and zero on the columns other rows
/// determine, whenever the declarations or the layout of X change.
struct DeterminedColumns {
    int first_row = 0;
    Segment columns; ///< empty: the constraint determines nothing
};

/// What a constraint gives the problem each cycle, as plain data:
///     lb <= C x_S <= ub
/// on the columns S of X (an equality where lb == ub). Views of the
/// matrices their writer keeps, like WeightedRows.
struct BoundedRows {
    const math::ConstraintFunction* function = nullptr; ///< C, lb and ub
    const std::vector<Segment>* columns = nullptr;      ///< S
    /// C is the identity: the rows are bounds of the variables S.
    bool bound = false;
    /// > 0: the rows may be violated at the cost 1/2 w s^2 per row
    /// (GenericConstraint::makeSoft); 0: they hold.
    double soft_weight = 0.0;
    DeterminedColumns determined;
    const std::string* name = nullptr; ///< who wrote them, for messages

    int rows() const { return function->rows(); }
    bool isSoft() const { return soft_weight > 0.0; }
};

} // namespace orca::optim
