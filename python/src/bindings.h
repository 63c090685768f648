#pragma once

// Shared by every binding file: the same type casters must be visible in every
// translation unit (shared_ptr, Eigen, strings, vectors), or nanobind would
// treat a type differently from one file to the next.
#include <orca/orca.h>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/function.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>
#include <nanobind/trampoline.h>

#include <string>
#include <tuple>

// nanobind 3's trampolines size themselves (NB_TRAMPOLINE(Base)) and deliver
// a Python override's super().hook() call to the C++ base instead of back to
// the override; with nanobind 2 that call would recurse without end.
static_assert(NB_VERSION_MAJOR >= 3, "the orca Python bindings need nanobind >= 3");

namespace orca::python {

namespace nb = nanobind;

// One function per C++ namespace, each filling the submodule of the same
// name. module.cc calls them in dependency order: a base class must be bound
// before the classes deriving from it, and an enum before a default argument
// uses it.
void bindMath(nb::module_& m);
void bindRobot(nb::module_& m);
void bindOptim(nb::module_& m);
void bindCommon(nb::module_& m);
void bindTask(nb::module_& m);
void bindConstraint(nb::module_& m);
void bindConfiguration(nb::module_& m);
/// A pose trajectory's (pose, velocity, acceleration) at t as one Python
/// tuple, from its C++ method filling the three.
template <class Trajectory,
          void (Trajectory::*Sample)(double, Eigen::Matrix4d&, math::Vector6d&, math::Vector6d&) const>
std::tuple<Eigen::Matrix4d, math::Vector6d, math::Vector6d> samplePose(const Trajectory& trajectory, double t)
{
    Eigen::Matrix4d pose;
    math::Vector6d velocity, acceleration;
    (trajectory.*Sample)(t, pose, velocity, acceleration);
    return {pose, velocity, acceleration};
}

void bindTrajectory(nb::module_& m);
void bindLocomotion(nb::module_& m);
void bindRuntime(nb::module_& m);

/// "3x9", for error messages about matrix shapes.
inline std::string shapeString(Eigen::Index rows, Eigen::Index cols)
{
    return std::to_string(rows) + "x" + std::to_string(cols);
}

/// Copies `value` into `target` when the shapes agree. Python setters use it
/// so that a wrong size raises a clear orca::Error (RuntimeError) instead of
/// silently resizing a matrix the problem assembly relies on.
template <class Target, class Value>
void assignChecked(Target& target, const Value& value, const std::string& what)
{
    if (value.rows() != target.rows() || value.cols() != target.cols())
        throw Error(what + " is " + shapeString(target.rows(), target.cols()) + ", got " +
                    shapeString(value.rows(), value.cols()) + "; resize the function first (in onResize)");
    target = value;
}

} // namespace orca::python
