// First bindings: the robot model. The rest of the API follows the same pattern.
#include <orca/orca.h>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

namespace nb = nanobind;
using orca::robot::BaseType;
using orca::robot::RobotModel;

NB_MODULE(_orca, m)
{
    m.doc() = "ORCA whole-body controller (C++ core)";
    m.attr("__version__") = "0.1.0";
    // orca::Error is a std::runtime_error: nanobind raises it as RuntimeError with its message.

    auto robot = m.def_submodule("robot", "Robot models: URDF loading, state, kinematics and dynamics");
    nb::enum_<BaseType>(robot, "BaseType")
        .value("Fixed", BaseType::Fixed)
        .value("Floating", BaseType::Floating);

    nb::class_<RobotModel>(robot, "RobotModel", "A robot's kinematic and dynamic model and its current state")
        .def(nb::init<std::string>(), nb::arg("name") = "")
        .def("loadModelFromFile", &RobotModel::loadModelFromFile, nb::arg("urdf_url"),
             nb::arg("base") = BaseType::Fixed)
        .def("loadModelFromString", &RobotModel::loadModelFromString, nb::arg("urdf_xml"),
             nb::arg("base") = BaseType::Fixed)
        .def("isInitialized", &RobotModel::isInitialized)
        .def("getName", &RobotModel::getName)
        .def("setBaseFrame", &RobotModel::setBaseFrame)
        .def("getBaseFrame", &RobotModel::getBaseFrame)
        .def("setGravity", &RobotModel::setGravity)
        .def("getGravity", &RobotModel::getGravity)
        .def("setRobotState",
             nb::overload_cast<const Eigen::VectorXd&, const Eigen::VectorXd&>(&RobotModel::setRobotState),
             nb::arg("joint_pos"), nb::arg("joint_vel"))
        .def("setRobotState",
             nb::overload_cast<const Eigen::Matrix4d&, const Eigen::VectorXd&, const orca::math::Vector6d&,
                               const Eigen::VectorXd&, const Eigen::Vector3d&>(&RobotModel::setRobotState),
             nb::arg("world_H_base"), nb::arg("joint_pos"), nb::arg("base_vel"), nb::arg("joint_vel"),
             nb::arg("gravity"))
        .def("isStateValid", &RobotModel::isStateValid)
        .def("getNrOfDegreesOfFreedom", &RobotModel::getNrOfDegreesOfFreedom)
        .def("getJointNames", &RobotModel::getJointNames)
        .def("getJointPosMin", &RobotModel::getJointPosMin)
        .def("getJointPosMax", &RobotModel::getJointPosMax)
        .def("getJointVelMax", &RobotModel::getJointVelMax)
        .def("getJointTorqueMax", &RobotModel::getJointTorqueMax)
        .def("getMassMatrix", &RobotModel::getMassMatrix)
        .def("getGeneralizedBiasForces", &RobotModel::getGeneralizedBiasForces)
        .def("getGeneralizedGravityTorques", &RobotModel::getGeneralizedGravityTorques)
        .def("getTransform", nb::overload_cast<const std::string&>(&RobotModel::getTransform, nb::const_))
        .def("getFrameFreeFloatingJacobian",
             nb::overload_cast<const std::string&>(&RobotModel::getFrameFreeFloatingJacobian, nb::const_))
        .def("getFrameBiasAcc", nb::overload_cast<const std::string&>(&RobotModel::getFrameBiasAcc, nb::const_))
        .def("getCenterOfMassPosition", &RobotModel::getCenterOfMassPosition);
}
