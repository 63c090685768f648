#pragma once

#include <orca/math/Types.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace orca::common {

/// One node of a YAML configuration document, with its path
/// ("controller.tasks[2].servo") for error messages. yaml-cpp stays inside
/// the library: tasks and constraints, including a user's, read their
/// parameters through this class only.
///
/// Reading never throws: a missing required key, a value of the wrong type or
/// size records a problem (path, what was found, what was expected) in the
/// document's list and returns a neutral value, so that one pass reports
/// every problem at once. Every key that is read (or asked for with has()) is
/// marked as known; ConfigurationDocument::checkUnknownKeys() reports the rest.
class ConfigurationNode {
public:
    struct Document;

    ConfigurationNode(std::shared_ptr<Document> document, std::shared_ptr<const void> node, std::string path);

    const std::string& path() const { return path_; }
    /// Path of a key of this node: "controller.tasks[2]" + "servo".
    std::string pathOf(const std::string& key) const;

    bool has(const std::string& key) const;
    bool isMap() const;
    bool isSequence() const;
    ConfigurationNode child(const std::string& key) const;
    /// The elements of a sequence under `key` (a problem when it is not one).
    std::vector<ConfigurationNode> sequence(const std::string& key) const;

    std::string getString(const std::string& key) const;
    std::string getString(const std::string& key, const std::string& fallback) const;
    /// A string or a list of strings (empty when the key is absent).
    std::vector<std::string> getStringList(const std::string& key) const;
    double getDouble(const std::string& key) const;
    double getDouble(const std::string& key, double fallback) const;
    int getInt(const std::string& key, int fallback) const;
    bool getBool(const std::string& key, bool fallback) const;
    /// A list of `size` numbers (any length when size < 0); with
    /// `scalar_broadcast`, a single number stands for `size` equal entries.
    Eigen::VectorXd getVector(const std::string& key, int size, bool scalar_broadcast = false) const;
    Eigen::VectorXd getVector(const std::string& key, int size, bool scalar_broadcast,
                              const Eigen::VectorXd& fallback) const;
    /// A pose as {position: [x, y, z], orientation: [qw, qx, qy, qz]} (both
    /// optional, identity by default), returned as a 4x4 transform.
    Eigen::Matrix4d getPose(const std::string& key) const;
    /// One of `choices` (case-sensitive); returns its index, -1 on a problem.
    int getChoice(const std::string& key, const std::vector<std::string>& choices, int fallback) const;

    /// Records a problem at `key` of this node (or at the node with an empty key).
    void reportError(const std::string& key, const std::string& message) const;
    /// Leaves this node's keys out of the unknown-key check (e.g. for an
    /// object whose type is unknown: its keys cannot be judged).
    void skipUnknownKeyCheck() const;
    /// Runs `apply` (typically a setter) and records an orca::Error it throws
    /// as a problem at `key`.
    void guard(const std::string& key, const std::function<void()>& apply) const;

private:
    std::string describe(const std::string& key) const;

    std::shared_ptr<Document> document_;
    std::shared_ptr<const void> node_;
    std::string path_;
};

/// A parsed YAML document and the problems found while reading it.
class ConfigurationDocument {
public:
    /// Parse errors become problems (no throw).
    static ConfigurationDocument fromString(const std::string& yaml, const std::string& source = "<string>");
    static ConfigurationDocument fromFile(const std::string& path);

    ConfigurationNode root() const;
    const std::string& source() const;

    /// Adds a problem for every key of the document that nobody read.
    void checkUnknownKeys();
    /// The keys the readers of the map at `path` ("controller.tasks[2]", ""
    /// for the top) asked for, present in the document or not.
    std::vector<std::string> knownKeys(const std::string& path) const;
    const std::vector<std::string>& problems() const;
    /// Throws orca::Error listing every problem, if there is any.
    void throwIfProblems() const;

private:
    ConfigurationDocument() = default;
    std::shared_ptr<ConfigurationNode::Document> document_;
};

} // namespace orca::common
