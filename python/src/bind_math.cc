// orca.math: the affine functions tasks and constraints fill, and SE(3) errors.
#include "bindings.h"

namespace orca::python {

using math::ConstraintFunction;
using math::WeightedEuclidianNormFunction;
using namespace nb::literals;

void bindMath(nb::module_& m)
{
    // E(), f(), C() and the bounds are returned as writable numpy views
    // (reference_internal: the view keeps the function's owner alive), because
    // a task written in Python fills them in place each cycle. A view is
    // valid until the next resize(), which reallocates the storage: take it
    // again after resizing instead of keeping it.
    nb::class_<WeightedEuclidianNormFunction>(
        m, "WeightedEuclidianNormFunction",
        "The affine residual r(x) = E x + f measured with a diagonal weighted norm:\n"
        "||E x + f||^2_W = x' (E' W E) x + 2 x' (E' W f) + f' W f, W = diag(norm_weights).\n"
        "A task fills E and f each cycle; the problem adds w * Hessian and w * gradient to the QP.")
        .def(nb::init<>())
        .def("resize", &WeightedEuclidianNormFunction::resize, "rows"_a, "cols"_a,
             "E becomes rows x cols (zeros), f and the norm weights rows long (f zero, weights 1).")
        .def("rows", &WeightedEuclidianNormFunction::rows)
        .def("cols", &WeightedEuclidianNormFunction::cols)
        .def(
            "E", [](WeightedEuclidianNormFunction& n) -> Eigen::MatrixXd& { return n.E(); },
            nb::rv_policy::reference_internal,
            "E as a writable numpy view: `norm.E()[:] = M` writes the C++ matrix. Valid until the next resize().")
        .def(
            "f", [](WeightedEuclidianNormFunction& n) -> Eigen::VectorXd& { return n.f(); },
            nb::rv_policy::reference_internal,
            "f as a writable numpy view: `norm.f()[:] = v` writes the C++ vector. Valid until the next resize().")
        .def(
            "setE",
            [](WeightedEuclidianNormFunction& n, const Eigen::MatrixXd& E) {
                assignChecked(n.E(), E, "WeightedEuclidianNormFunction.setE: E");
            },
            "E"_a, "Copies E in; its shape must be the one given to resize() (RuntimeError otherwise).")
        .def(
            "setf",
            [](WeightedEuclidianNormFunction& n, const Eigen::VectorXd& f) {
                assignChecked(n.f(), f, "WeightedEuclidianNormFunction.setf: f");
            },
            "f"_a, "Copies f in; its size must be the rows given to resize() (RuntimeError otherwise).")
        .def("setNormWeights", &WeightedEuclidianNormFunction::setNormWeights, "weights"_a,
             "Per-row weights of the norm (all 1 by default), non-negative.")
        .def("getNormWeights", &WeightedEuclidianNormFunction::getNormWeights)
        .def("computeQuadraticCost", &WeightedEuclidianNormFunction::computeQuadraticCost,
             "Computes E' W E and E' W f from the current E and f.")
        .def("getHessian", &WeightedEuclidianNormFunction::getHessian, "E' W E (a copy).")
        .def("getGradient", &WeightedEuclidianNormFunction::getGradient, "E' W f (a copy).")
        .def("evaluate", &WeightedEuclidianNormFunction::evaluate, "x"_a, "||E x + f||^2_W at x.");

    nb::class_<ConstraintFunction>(
        m, "ConstraintFunction",
        "A double-bounded linear function lb <= C x <= ub (an equality where lb == ub, unbounded where a bound "
        "is infinite).")
        .def(nb::init<>())
        .def("resize", &ConstraintFunction::resize, "rows"_a, "cols"_a,
             "C becomes rows x cols (zeros), with bounds -inf / +inf.")
        .def("rows", &ConstraintFunction::rows)
        .def("cols", &ConstraintFunction::cols)
        .def(
            "C", [](ConstraintFunction& c) -> Eigen::MatrixXd& { return c.C(); }, nb::rv_policy::reference_internal,
            "C as a writable numpy view: `fn.C()[:] = M` writes the C++ matrix. Valid until the next resize().")
        .def(
            "lowerBound", [](ConstraintFunction& c) -> Eigen::VectorXd& { return c.lowerBound(); },
            nb::rv_policy::reference_internal, "lb as a writable numpy view. Valid until the next resize().")
        .def(
            "upperBound", [](ConstraintFunction& c) -> Eigen::VectorXd& { return c.upperBound(); },
            nb::rv_policy::reference_internal, "ub as a writable numpy view. Valid until the next resize().")
        .def(
            "setC",
            [](ConstraintFunction& c, const Eigen::MatrixXd& C) {
                assignChecked(c.C(), C, "ConstraintFunction.setC: C");
            },
            "C"_a, "Copies C in; its shape must be the one given to resize() (RuntimeError otherwise).")
        .def(
            "setLowerBound",
            [](ConstraintFunction& c, const Eigen::VectorXd& lb) {
                assignChecked(c.lowerBound(), lb, "ConstraintFunction.setLowerBound: lb");
            },
            "lb"_a)
        .def(
            "setUpperBound",
            [](ConstraintFunction& c, const Eigen::VectorXd& ub) {
                assignChecked(c.upperBound(), ub, "ConstraintFunction.setUpperBound: ub");
            },
            "ub"_a)
        .def(
            "setBounds",
            [](ConstraintFunction& c, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
                assignChecked(c.lowerBound(), lb, "ConstraintFunction.setBounds: lb");
                assignChecked(c.upperBound(), ub, "ConstraintFunction.setBounds: ub");
            },
            "lb"_a, "ub"_a, "Copies both bounds in (sizes checked against the rows).")
        .def("violation", &ConstraintFunction::violation, "x"_a,
             "Largest violation of the bounds at x (0 when satisfied).");

    m.def("log3", &math::log3, "R"_a,
          "Rotation vector of R (axis * angle, angle in [0, pi]): the inverse of the exponential map on SO(3).");
    m.def("poseError", &math::poseError, "desired"_a, "current"_a,
          "Error taking the pose `current` to `desired` (both world_H_frame, 4x4), in world axes at the frame "
          "origin: [p_desired - p_current ; log3(R_desired R_current')].");
}

} // namespace orca::python
