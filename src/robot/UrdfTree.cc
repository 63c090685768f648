#include "robot/UrdfTree.h"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <map>
#include <sstream>
#include <stdexcept>

namespace orca::robot {

std::vector<UrdfMimic> readUrdfTree(const std::string& urdf_xml)
{
    namespace pt = boost::property_tree;
    pt::ptree document;
    std::istringstream text(urdf_xml);
    try {
        pt::read_xml(text, document);
    } catch (const pt::xml_parser_error& e) {
        throw std::runtime_error(std::string("not well-formed XML: ") + e.message() + " at line " +
                                 std::to_string(e.line()));
    }
    const auto robot = document.get_child_optional("robot");
    if (!robot)
        throw std::runtime_error("no <robot> element at the top");
    // child link -> (joint, parent link)
    std::map<std::string, std::pair<std::string, std::string>> parent_of;
    std::vector<UrdfMimic> mimic_tags;
    for (const auto& [tag, element] : *robot) {
        if (tag != "joint")
            continue;
        const std::string joint = element.get("<xmlattr>.name", "");
        if (const auto mimic = element.get_child_optional("mimic"))
            mimic_tags.push_back({joint, mimic->get("<xmlattr>.joint", ""), mimic->get("<xmlattr>.multiplier", 1.0),
                                  mimic->get("<xmlattr>.offset", 0.0)});
        const std::string parent = element.get("parent.<xmlattr>.link", "");
        const std::string child = element.get("child.<xmlattr>.link", "");
        if (child.empty())
            continue; // the parser reports what is missing
        const auto [it, inserted] = parent_of.emplace(child, std::make_pair(joint, parent));
        if (!inserted)
            throw std::runtime_error("link '" + child + "' is the child of joints '" + it->second.first + "' and '" +
                                     joint + "': the joints of a URDF form a tree");
    }
    for (const auto& [link, joint_and_parent] : parent_of) {
        std::string at = joint_and_parent.second;
        for (std::size_t steps = 0; parent_of.count(at) > 0; ++steps) {
            if (at == link || steps > parent_of.size())
                throw std::runtime_error("the joints above link '" + link +
                                         "' come back to it: the joints of a URDF form a tree");
            at = parent_of.at(at).second;
        }
    }
    return mimic_tags;
}

} // namespace orca::robot
