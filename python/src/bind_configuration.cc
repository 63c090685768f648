// orca.common (configuration): YAML documents, the type registry and
// controllers built from YAML, shared with C++.
#include "bindings.h"

#include <nanobind/stl/function.h>

namespace orca::python {

using common::ConfigurationDocument;
using common::ConfigurationNode;
using common::ControllerConfiguration;
using common::Factory;
using common::TypeDescription;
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
        .def("knownKeys", &ConfigurationDocument::knownKeys, "path"_a,
             "The keys the readers of the map at path ('controller.tasks[2]', '' for the top) asked for, present "
             "or not.")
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

    nb::class_<TypeDescription> description(
        m, "TypeDescription",
        "What the YAML reference says of a task or constraint type: a summary and each key its loader reads.");
    nb::class_<TypeDescription::Key>(description, "Key", "One key: its name, an example value, its default, its meaning.")
        .def(nb::init<>())
        .def(
            "__init__",
            [](TypeDescription::Key* key, std::string name, std::string example, std::string fallback,
               std::string meaning) {
                new (key) TypeDescription::Key{std::move(name), std::move(example), std::move(fallback),
                                               std::move(meaning)};
            },
            "name"_a, "example"_a, "fallback"_a, "meaning"_a)
        .def_rw("name", &TypeDescription::Key::name, "e.g. 'friction_coeff'; 'servo.kp' for a key under servo")
        .def_rw("example", &TypeDescription::Key::example, "a value as YAML writes it")
        .def_rw("fallback", &TypeDescription::Key::fallback,
                "what holds when the key is absent ('required' if it must be given)")
        .def_rw("meaning", &TypeDescription::Key::meaning);
    description.def(nb::init<>())
        .def(
            "__init__",
            [](TypeDescription* d, std::string summary, std::vector<TypeDescription::Key> keys) {
                new (d) TypeDescription{std::move(summary), std::move(keys)};
            },
            "summary"_a, "keys"_a = std::vector<TypeDescription::Key>{})
        .def_rw("summary", &TypeDescription::summary)
        .def_rw("keys", &TypeDescription::keys);

    nb::class_<Factory>(
        m, "Factory",
        "The registry of the task and constraint types a configuration can name in `type:`, each with a creator "
        "and a loader. For every object, the keys every task has (ramp_duration, weight, priority_level, "
        "norm_weights) or every constraint has (soft_weight, ramp_duration) are read first, then the type's "
        "loader reads its own keys, once the object is attached to its controller.")
        .def_static("instance", &Factory::instance, nb::rv_policy::reference)
        .def(
            "registerTask",
            [](Factory& f, const std::string& type, Factory::TaskCreator creator, PythonLoader<GenericTask> loader,
               TypeDescription description) {
                f.registerTask(type, std::move(creator), fromPython(std::move(loader)), std::move(description));
            },
            "type"_a, "creator"_a, "loader"_a.none() = nb::none(), "description"_a = TypeDescription{},
            "creator(name, node) returns the task (e.g. a Python subclass of GenericTask); loader(task, node), "
            "if given, reads the type's own keys into it once it is added to the controller, e.g.\n"
            "    Factory.instance().registerTask('Spring', lambda name, node: Spring(name),\n"
            "        lambda task, node: task.setStiffness(node.getDouble('stiffness')))\n"
            "A creator may also read keys from the node itself (those it needs to build the object).")
        .def(
            "registerConstraint",
            [](Factory& f, const std::string& type, Factory::ConstraintCreator creator,
               PythonLoader<GenericConstraint> loader, TypeDescription description) {
                f.registerConstraint(type, std::move(creator), fromPython(std::move(loader)), std::move(description));
            },
            "type"_a, "creator"_a, "loader"_a.none() = nb::none(), "description"_a = TypeDescription{},
            "creator(name, node) returns the constraint; loader(constraint, node), if given, reads the type's own "
            "keys into it once it is added to the controller.")
        .def("createTask", &Factory::createTask, "type"_a, "name"_a, "node"_a,
             "A new task of a registered type (None for an unknown type); its keys are read by loadTask, once it "
             "is added to a controller.")
        .def("createConstraint", &Factory::createConstraint, "type"_a, "name"_a, "node"_a,
             "A new constraint of a registered type (None for an unknown type); its keys are read by "
             "loadConstraint, once it is added to a controller.")
        .def("loadTask", &Factory::loadTask, "type"_a, "task"_a, "node"_a,
             "Reads the keys every task has, then those of the loader registered for type.")
        .def("loadConstraint", &Factory::loadConstraint, "type"_a, "constraint"_a, "node"_a,
             "Reads the keys every constraint has, then those of the loader registered for type.")
        .def("getTaskTypes", &Factory::getTaskTypes)
        .def("getConstraintTypes", &Factory::getConstraintTypes)
        .def("getTaskDescription", &Factory::getTaskDescription, "type"_a,
             "The description registered with a task type (empty for an unknown type).")
        .def("getConstraintDescription", &Factory::getConstraintDescription, "type"_a,
             "The description registered with a constraint type (empty for an unknown type).")
        .def_static("getCommonTaskKeys", &Factory::getCommonTaskKeys, "The keys every task has.")
        .def_static("getCommonConstraintKeys", &Factory::getCommonConstraintKeys, "The keys every constraint has.");
}

} // namespace orca::python
