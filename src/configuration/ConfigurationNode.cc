#include <orca/common/Error.h>
#include <orca/configuration/ConfigurationNode.h>

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace orca::common {

struct ConfigurationNode::Document {
    std::string source;
    std::shared_ptr<const YAML::Node> root;
    std::vector<std::string> problems;
    /// For every map node read, the keys its reader knows about.
    std::map<std::string, std::set<std::string>> known_keys;
    std::set<std::string> skipped;
};

namespace {

const YAML::Node& yaml(const std::shared_ptr<const void>& node)
{
    return *static_cast<const YAML::Node*>(node.get());
}

std::shared_ptr<const void> holdNode(const YAML::Node& node)
{
    return std::make_shared<const YAML::Node>(node);
}

std::string join(const std::set<std::string>& keys)
{
    std::string out;
    for (const auto& key : keys)
        out += (out.empty() ? "" : ", ") + key;
    return out;
}

std::string describeNode(const YAML::Node& node)
{
    if (!node.IsDefined() || node.IsNull())
        return "nothing";
    if (node.IsScalar())
        return "'" + node.Scalar() + "'";
    if (node.IsSequence())
        return "a list of " + std::to_string(node.size());
    return "a map";
}

bool toDouble(const YAML::Node& node, double& value)
{
    if (!node.IsScalar())
        return false;
    try {
        value = node.as<double>();
        return true;
    } catch (const YAML::Exception&) {
        return false;
    }
}

} // namespace

ConfigurationNode::ConfigurationNode(std::shared_ptr<Document> document, std::shared_ptr<const void> node,
                                     std::string path)
    : document_(std::move(document))
    , node_(std::move(node))
    , path_(std::move(path))
{
}

std::string ConfigurationNode::pathOf(const std::string& key) const
{
    if (key.empty())
        return path_.empty() ? "<root>" : path_;
    return path_.empty() ? key : path_ + "." + key;
}

void ConfigurationNode::reportError(const std::string& key, const std::string& message) const
{
    document_->problems.push_back(pathOf(key) + ": " + message);
}

void ConfigurationNode::skipUnknownKeyCheck() const
{
    document_->skipped.insert(path_);
}

void ConfigurationNode::guard(const std::string& key, const std::function<void()>& apply) const
{
    try {
        apply();
    } catch (const Error& e) {
        reportError(key, e.what());
    }
}

bool ConfigurationNode::has(const std::string& key) const
{
    document_->known_keys[path_].insert(key);
    const YAML::Node& node = yaml(node_);
    return node.IsMap() && node[key].IsDefined();
}

bool ConfigurationNode::isMap() const { return yaml(node_).IsMap(); }
bool ConfigurationNode::isSequence() const { return yaml(node_).IsSequence(); }

std::string ConfigurationNode::describe(const std::string& key) const
{
    const YAML::Node& node = yaml(node_);
    return describeNode(node.IsMap() ? node[key] : YAML::Node());
}

ConfigurationNode ConfigurationNode::child(const std::string& key) const
{
    document_->known_keys[path_].insert(key);
    const YAML::Node& node = yaml(node_);
    const YAML::Node value = node.IsMap() ? node[key] : YAML::Node();
    const bool is_map = value.IsDefined() && value.IsMap();
    if (!is_map)
        reportError(key, value.IsDefined() ? "expected a map, found " + describeNode(value) : "missing (required)");
    // (Assigning to a YAML::Node writes into the document: build a new one instead.)
    return ConfigurationNode(document_, holdNode(is_map ? value : YAML::Node(YAML::NodeType::Map)), pathOf(key));
}

std::vector<ConfigurationNode> ConfigurationNode::sequence(const std::string& key) const
{
    std::vector<ConfigurationNode> elements;
    document_->known_keys[path_].insert(key);
    const YAML::Node& node = yaml(node_);
    const YAML::Node value = node.IsMap() ? node[key] : YAML::Node();
    if (!value.IsDefined() || value.IsNull())
        return elements;
    if (!value.IsSequence()) {
        reportError(key, "expected a list, found " + describeNode(value));
        return elements;
    }
    for (std::size_t i = 0; i < value.size(); ++i)
        elements.emplace_back(document_, holdNode(value[i]), pathOf(key) + "[" + std::to_string(i) + "]");
    return elements;
}

std::string ConfigurationNode::getString(const std::string& key) const
{
    if (!has(key)) {
        reportError(key, "missing (required), expected a string");
        return "";
    }
    return getString(key, "");
}

std::string ConfigurationNode::getString(const std::string& key, const std::string& fallback) const
{
    const YAML::Node& node = yaml(node_);
    if (!has(key))
        return fallback;
    const YAML::Node value = node[key];
    if (!value.IsScalar()) {
        reportError(key, "expected a string, found " + describeNode(value));
        return fallback;
    }
    return value.Scalar();
}

std::vector<std::string> ConfigurationNode::getStringList(const std::string& key) const
{
    std::vector<std::string> strings;
    if (!has(key))
        return strings;
    const YAML::Node value = yaml(node_)[key];
    if (value.IsScalar()) {
        strings.push_back(value.Scalar());
        return strings;
    }
    if (!value.IsSequence()) {
        reportError(key, "expected a string or a list of strings, found " + describeNode(value));
        return strings;
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
        if (!value[i].IsScalar()) {
            reportError(key + "[" + std::to_string(i) + "]", "expected a string, found " + describeNode(value[i]));
            continue;
        }
        strings.push_back(value[i].Scalar());
    }
    return strings;
}

double ConfigurationNode::getDouble(const std::string& key) const
{
    if (!has(key)) {
        reportError(key, "missing (required), expected a number");
        return 0.0;
    }
    return getDouble(key, 0.0);
}

double ConfigurationNode::getDouble(const std::string& key, double fallback) const
{
    if (!has(key))
        return fallback;
    double value = fallback;
    if (!toDouble(yaml(node_)[key], value)) {
        reportError(key, "expected a number, found " + describe(key));
        return fallback;
    }
    return value;
}

int ConfigurationNode::getInt(const std::string& key, int fallback) const
{
    const double value = getDouble(key, fallback);
    if (value != std::floor(value)) {
        reportError(key, "expected an integer, found " + describe(key));
        return fallback;
    }
    return static_cast<int>(value);
}

bool ConfigurationNode::getBool(const std::string& key, bool fallback) const
{
    if (!has(key))
        return fallback;
    try {
        return yaml(node_)[key].as<bool>();
    } catch (const YAML::Exception&) {
        reportError(key, "expected true or false, found " + describe(key));
        return fallback;
    }
}

Eigen::VectorXd ConfigurationNode::getVector(const std::string& key, int size, bool scalar_broadcast) const
{
    if (!has(key)) {
        reportError(key, "missing (required), expected a list of " +
                             (size >= 0 ? std::to_string(size) + " numbers" : std::string("numbers")));
        return Eigen::VectorXd::Zero(std::max(size, 0));
    }
    return getVector(key, size, scalar_broadcast, Eigen::VectorXd::Zero(std::max(size, 0)));
}

Eigen::VectorXd ConfigurationNode::getVector(const std::string& key, int size, bool scalar_broadcast,
                                             const Eigen::VectorXd& fallback) const
{
    if (!has(key))
        return fallback;
    const YAML::Node value = yaml(node_)[key];
    const std::string expected = (scalar_broadcast ? "a number or a list of " : "a list of ") +
                                 (size >= 0 ? std::to_string(size) + " numbers" : std::string("numbers"));
    double scalar = 0.0;
    if (scalar_broadcast && size >= 0 && toDouble(value, scalar))
        return Eigen::VectorXd::Constant(size, scalar);
    if (!value.IsSequence() || (size >= 0 && static_cast<int>(value.size()) != size)) {
        reportError(key, "expected " + expected + ", found " + describeNode(value));
        return fallback;
    }
    Eigen::VectorXd v(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
        if (!toDouble(value[i], v[static_cast<Eigen::Index>(i)])) {
            reportError(key + "[" + std::to_string(i) + "]", "expected a number, found " + describeNode(value[i]));
            return fallback;
        }
    }
    return v;
}

Eigen::Matrix4d ConfigurationNode::getPose(const std::string& key) const
{
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    const ConfigurationNode node = child(key);
    pose.topRightCorner<3, 1>() = node.getVector("position", 3, false, Eigen::Vector3d::Zero());
    const Eigen::VectorXd q = node.getVector("orientation", 4, false, Eigen::Vector4d(1, 0, 0, 0));
    const Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
    if (quaternion.norm() < 1e-9) {
        node.reportError("orientation", "expected a unit quaternion [qw, qx, qy, qz], found a zero one");
        return pose;
    }
    pose.topLeftCorner<3, 3>() = quaternion.normalized().toRotationMatrix();
    return pose;
}

int ConfigurationNode::getChoice(const std::string& key, const std::vector<std::string>& choices, int fallback) const
{
    if (!has(key))
        return fallback;
    const std::string value = getString(key, "");
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i] == value)
            return static_cast<int>(i);
    std::set<std::string> names(choices.begin(), choices.end());
    reportError(key, "expected one of " + join(names) + ", found " + describe(key));
    return fallback;
}

ConfigurationDocument ConfigurationDocument::fromString(const std::string& yaml_text, const std::string& source)
{
    ConfigurationDocument document;
    document.document_ = std::make_shared<ConfigurationNode::Document>();
    document.document_->source = source;
    try {
        document.document_->root = std::make_shared<const YAML::Node>(YAML::Load(yaml_text));
    } catch (const YAML::Exception& e) {
        document.document_->root = std::make_shared<const YAML::Node>(YAML::NodeType::Map);
        document.document_->problems.push_back(source + ": not valid YAML: " + e.what());
    }
    if (!document.document_->root->IsMap() && document.document_->problems.empty()) {
        document.document_->problems.push_back(source + ": expected a map at the top level, found " +
                                               describeNode(*document.document_->root));
        document.document_->root = std::make_shared<const YAML::Node>(YAML::NodeType::Map);
    }
    return document;
}

ConfigurationDocument ConfigurationDocument::fromFile(const std::string& path)
{
    std::ifstream file(path);
    if (!file) {
        ConfigurationDocument document = fromString("{}", path);
        document.document_->problems.push_back(path + ": cannot open the file, expected a readable YAML file");
        return document;
    }
    std::stringstream content;
    content << file.rdbuf();
    return fromString(content.str(), path);
}

ConfigurationNode ConfigurationDocument::root() const
{
    return ConfigurationNode(document_, document_->root, "");
}

const std::string& ConfigurationDocument::source() const { return document_->source; }

void ConfigurationDocument::checkUnknownKeys()
{
    auto& d = *document_;
    // Walks the nodes that were read; an unknown key's subtree is not entered.
    // An alias can make a node its own descendant (a: &a [*a]): no
    // configuration is nested that deep, so the walk stops there and says so.
    constexpr int kMaxDepth = 64;
    std::function<void(const YAML::Node&, const std::string&, int)> walk = [&](const YAML::Node& node,
                                                                              const std::string& path, int depth) {
        if (depth > kMaxDepth) {
            d.problems.push_back(path + ": nested more than " + std::to_string(kMaxDepth) +
                                 " levels deep (an alias inside its own anchor?)");
            return;
        }
        if (node.IsSequence()) {
            for (std::size_t i = 0; i < node.size(); ++i)
                walk(node[i], path + "[" + std::to_string(i) + "]", depth + 1);
            return;
        }
        if (!node.IsMap())
            return;
        const auto known = d.known_keys.find(path);
        if (known == d.known_keys.end() || d.skipped.count(path) > 0)
            return; // read as a whole, not judged, or not read at all (then reported at its parent)
        for (auto it = node.begin(); it != node.end(); ++it) {
            const std::string key = it->first.Scalar();
            const std::string child_path = path.empty() ? key : path + "." + key;
            if (known->second.count(key) == 0)
                d.problems.push_back(child_path + ": unknown key (expected one of: " + join(known->second) + ")");
            else
                walk(it->second, child_path, depth + 1);
        }
    };
    walk(*d.root, "", 0);
}

std::vector<std::string> ConfigurationDocument::knownKeys(const std::string& path) const
{
    const auto known = document_->known_keys.find(path);
    if (known == document_->known_keys.end())
        return {};
    return {known->second.begin(), known->second.end()};
}

const std::vector<std::string>& ConfigurationDocument::problems() const { return document_->problems; }

void ConfigurationDocument::throwIfProblems() const
{
    const auto& problems = document_->problems;
    if (problems.empty())
        return;
    std::string message = std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems") +
                          " in " + document_->source + ":";
    for (const auto& problem : problems)
        message += "\n  " + problem;
    throw Error(message);
}

} // namespace orca::common
