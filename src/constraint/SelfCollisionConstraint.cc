#include <orca/common/Error.h>
#include <orca/constraint/SelfCollisionConstraint.h>
#include <orca/robot/RobotModel.h>

#include "collision/CollisionScene.h"
#include "collision/RobotGeometry.h"

namespace orca::constraint {

SelfCollisionConstraint::SelfCollisionConstraint(std::string name) : CollisionAvoidanceConstraint(std::move(name)) {}

void SelfCollisionConstraint::setSrdf(const std::string& srdf) { changeScene(srdf_, srdf); }

void SelfCollisionConstraint::removePair(const std::string& link_a, const std::string& link_b)
{
    auto removed = removed_;
    removed.emplace_back(link_a, link_b);
    changeScene(removed_, std::move(removed));
}

void SelfCollisionConstraint::setLinks(const std::vector<std::string>& links) { changeScene(links_, links); }

std::vector<std::pair<std::string, std::string>> SelfCollisionConstraint::getLinkPairs() const
{
    std::vector<std::pair<std::string, std::string>> links;
    for (int k = 0; k < getNumberOfPairs(); ++k)
        links.emplace_back(getShapeFrame(scene().pair(k).first()), getShapeFrame(scene().pair(k).second()));
    return links;
}

void SelfCollisionConstraint::buildScene(collision::CollisionScene& scene)
{
    auto& geometry = robotGeometry();
    if (!srdf_.empty())
        geometry.removeSrdfPairs(srdf_);
    for (const auto& [a, b] : removed_) {
        for (const auto& link : {a, b})
            if (!robot().hasFrame(link))
                throw Error("'" + getName() + "': cannot remove the pair (" + a + ", " + b + "): robot '" +
                            robot().getName() + "' has no link '" + link + "'");
        geometry.removeLinkPair(a, b);
    }
    if (!links_.empty()) {
        std::vector<int> chosen;
        for (const auto& link : links_) {
            const auto on = collision::bodiesMatching(geometry, link, getName(), robot().getName());
            chosen.insert(chosen.end(), on.begin(), on.end());
        }
        geometry.keepPairsWith(chosen);
    }
    for (const auto& body : geometry.bodies())
        scene.addBody(body);
    for (const auto& [a, b] : geometry.pairs())
        scene.addPair(a, b);
}

} // namespace orca::constraint
