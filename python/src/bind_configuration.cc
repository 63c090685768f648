// orca.common (configuration): YAML documents, the type registry and
// controllers built from YAML, shared with C++.
#include "bindings.h"

#include <nanobind/stl/function.h>

namespace orca::python {

using common::ConfigurationDocument;
using common::ConfigurationNode;
using common::ControllerConfiguration;
using common::Factory;
using constraint::GenericConstraint;
using task::GenericTask;
using namespace nb::literals;

namespace {

/// A loader written in Python. It takes the object by pointer: nanobind
/// passes a reference argument by copy (tasks cannot be copied), a pointer as
/// the Python object that already holds it (a Python subclass stays itself).
template <class Object>
using PythonLoader = std::function<void(Object*, const ConfigurationNode&)>;

template <class Object>
std::function<void(Object&, const ConfigurationNode&)> fromPython(PythonLoader<Object> load)
{
    if (!load)
        return {};
    return [load = std::move(load)](Object& object, const ConfigurationNode& node) { load(&object, node); };
}

} // namespace

void bindConfiguration(nb::module_& m)
{
    nb::class_<ConfigurationNode>(
        m, "ConfigurationNode",
        "One node of a YAML configuration with its path (controller.tasks[2].servo). Reading never raises: a "
        "problem (missing key, wrong type or size) is recorded with its path in the document, and a neutral "
        "value is returned, so one pass reports every problem.")
        .def("path", &ConfigurationNode::path)
        .def("pathOf", &ConfigurationNode::pathOf, "key"_a)
        .def("has", &ConfigurationNode::has, "key"_a)
        .def("isMap", &ConfigurationNode::isMap)
        .def("isSequence", &ConfigurationNode::isSequence)
        .def("child", &ConfigurationNode::child, "key"_a)
        .def("sequence", &ConfigurationNode::sequence, "key"_a)
        .def("getString", nb::overload_cast<const std::string&>(&ConfigurationNode::getString, nb::const_), "key"_a)
        .def("getString", nb::overload_cast<const std::string&, const std::string&>(&ConfigurationNode::getString, nb::const_),
             "key"_a, "fallback"_a)
        .def("getStringList", &ConfigurationNode::getStringList, "key"_a)
        .def("getDouble", nb::overload_cast<const std::string&>(&ConfigurationNode::getDouble, nb::const_), "key"_a)
        .def("getDouble", nb::overload_cast<const std::string&, double>(&ConfigurationNode::getDouble, nb::const_),
             "key"_a, "fallback"_a)
        .def("getInt", &ConfigurationNode::getInt, "key"_a, "fallback"_a)
        .def("getBool", &ConfigurationNode::getBool, "key"_a, "fallback"_a)
        .def("getVector",
             nb::overload_cast<const std::string&, int, bool>(&ConfigurationNode::getVector, nb::const_), "key"_a,
             "size"_a, "scalar_broadcast"_a = false, "A list of `size` numbers (any length when size < 0).")
        .def("getVector",
             nb::overload_cast<const std::string&, int, bool, const Eigen::VectorXd&>(&ConfigurationNode::getVector,
                                                                                    nb::const_),
             "key"_a, "size"_a, "scalar_broadcast"_a, "fallback"_a)
        .def("getPose", &ConfigurationNode::getPose, "key"_a,
             "{position: [x, y, z], orientation: [qw, qx, qy, qz]} as a 4x4 transform.")
        .def("getChoice", &ConfigurationNode::getChoice, "key"_a, "choices"_a, "fallback"_a)
        .def("reportError", &ConfigurationNode::reportError, "key"_a, "message"_a)
        .def("skipUnknownKeyCheck", &ConfigurationNode::skipUnknownKeyCheck);

    nb::class_<ConfigurationDocument>(m, "ConfigurationDocument",
                                      "A parsed YAML document and the problems found while reading it.")
        .def_static("fromString", &ConfigurationDocument::fromString, "yaml"_a, "source"_a = "<string>")
        .def_static("fromFile", &ConfigurationDocument::fromFile, "path"_a)
        .def("root", &ConfigurationDocument::root)
        .def("source", &ConfigurationDocument::source)
        .def("checkUnknownKeys", &ConfigurationDocument::checkUnknownKeys,
             "Adds a problem for every key nobody read.")
        .def("problems", &ConfigurationDocument::problems)
        .def("throwIfProblems", &ConfigurationDocument::throwIfProblems,
             "Raises RuntimeError listing every problem, if any.");

    nb::class_<ControllerConfiguration>(
        m, "ControllerConfiguration",
        "A robot and its controller built from YAML (keys robot and controller, see the C++ header for the "
        "format). Every problem is reported with its YAML path, all at once.")
        .def_ro("robot", &ControllerConfiguration::robot)
        .def_ro("controller", &ControllerConfiguration::controller)
        .def_ro("home_posture", &ControllerConfiguration::home_posture)
        .def_static("fromFile", &ControllerConfiguration::fromFile, "path"_a)
        .def_static("fromString", &ControllerConfiguration::fromString, "yaml"_a)
        .def_static("fromNode", &ControllerConfiguration::fromNode, "root"_a,
                    "Builds from the robot and controller keys of root, recording problems in its document.")
        .def_static("check", &ControllerConfiguration::check, "path"_a, "Every problem of a file ([] if valid).");

    nb::class_<Factory>(
        m, "Factory",
        "The registry of the task and constraint types a configuration can name in `type:`, each with a creator "
        "and a loader. For every object, the keys every task has (ramp_duration, weight, priority_level, "
        "norm_weights) or every constraint has (soft_weight, ramp_duration) are read first, then the type's "
        "loader reads its own keys, once the object is attached to its controller.")
        .def_static("instance", &Factory::instance, nb::rv_policy::reference)
        .def(
            "registerTask",
            [](Factory& f, const std::string& type, Factory::TaskCreator creator, PythonLoader<GenericTask> loader) {
                f.registerTask(type, std::move(creator), fromPython(std::move(loader)));
            },
            "type"_a, "creator"_a, "loader"_a.none() = nb::none(),
            "creator(name, node) returns the task (e.g. a Python subclass of GenericTask); loader(task, node), "
            "if given, reads the type's own keys into it once it is added to the controller, e.g.\n"
            "    Factory.instance().registerTask('Spring', lambda name, node: Spring(name),\n"
            "        lambda task, node: task.setStiffness(node.getDouble('stiffness')))\n"
            "A creator may also read keys from the node itself (those it needs to build the object).")
        .def(
            "registerConstraint",
            [](Factory& f, const std::string& type, Factory::ConstraintCreator creator,
               PythonLoader<GenericConstraint> loader) {
                f.registerConstraint(type, std::move(creator), fromPython(std::move(loader)));
            },
            "type"_a, "creator"_a, "loader"_a.none() = nb::none(),
            "creator(name, node) returns the constraint; loader(constraint, node), if given, reads the type's own "
            "keys into it once it is added to the controller.")
        .def("loadTask", &Factory::loadTask, "type"_a, "task"_a, "node"_a,
             "Reads the keys every task has, then those of the loader registered for type.")
        .def("loadConstraint", &Factory::loadConstraint, "type"_a, "constraint"_a, "node"_a,
             "Reads the keys every constraint has, then those of the loader registered for type.")
        .def("getTaskTypes", &Factory::getTaskTypes)
        .def("getConstraintTypes", &Factory::getConstraintTypes);
}

} // namespace orca::python
