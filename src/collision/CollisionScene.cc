#include "collision/CollisionScene.h"

#include <algorithm>

namespace orca::collision {

int CollisionScene::addBody(CollisionBody body)
{
    bodies_.push_back(std::move(body));
    return static_cast<int>(bodies_.size()) - 1;
}

void CollisionScene::addPair(int first, int second)
{
    pairs_.push_back(std::make_unique<PairDistance>(first, second, bodies_[first], bodies_[second]));
    entry_damping_.push_back(0.0);
}

void CollisionScene::placeWorldBody(int body, const Eigen::Matrix4d& pose, const Eigen::Matrix<double, 6, 1>& velocity)
{
    auto& b = bodies_[body];
    b.world_pose.setRotation(pose.topLeftCorner<3, 3>());
    b.world_pose.setTranslation(pose.topRightCorner<3, 1>());
    b.world_velocity = velocity;
}

void CollisionScene::reserve(int budget)
{
    within_.reserve(pairs_.size());
    closest_.reserve(budget);
}

void CollisionScene::update(const robot::RobotModel& robot, double reach, int budget, bool twists)
{
    for (auto& body : bodies_)
        body.place(robot, 0.5 * reach, twists);
    within_.clear();
    smallest_ = std::numeric_limits<double>::infinity();
    for (int k = 0; k < pairCount(); ++k) {
        auto& pair = *pairs_[k];
        const auto& a = bodies_[pair.first()];
        const auto& b = bodies_[pair.second()];
        if (pair.mayComeWithin(a, b, reach)) {
            pair.compute(a, b);
            smallest_ = std::min(smallest_, pair.distance());
            if (pair.distance() < reach) {
                within_.push_back(k);
                continue;
            }
        }
        entry_damping_[k] = 0.0; // outside: it enters afresh next time
    }
    const auto closer = [&](int i, int j) { return pairs_[i]->distance() < pairs_[j]->distance(); };
    const auto kept = std::min<std::size_t>(within_.size(), static_cast<std::size_t>(budget));
    std::partial_sort(within_.begin(), within_.begin() + kept, within_.end(), closer);
    closest_.assign(within_.begin(), within_.begin() + kept);
}

} // namespace orca::collision
