#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace orca::collision {
class CollisionScene;
class RobotGeometry;
} // namespace orca::collision

namespace orca::constraint {

/// What self-collision and obstacle avoidance share: the distance d between
/// pairs of convex shapes kept above a minimum d_s by the velocity damper of
/// Faverjon and Tournassoud (ICRA 1987), in the inequality form of Kanoun,
/// Lamiraux and Wieber (IEEE T-RO 2011):
///     d_dot >= -xi (d - d_s) / (d_i - d_s)      while d < d_i,
/// with d_i the influence distance and xi the damping (m/s: the approach
/// speed allowed at d_i, falling to 0 at d_s; a pair below d_s is pushed
/// apart). It is held on the velocity at the end of the control period,
/// d_dot + d_ddot dt, which is linear in the generalised acceleration:
///     n'(J_b - J_a) dnu >= (-xi (d - d_s)/(d_i - d_s) - d_dot) / dt - b
/// where p_a, p_b are the closest points of the two shapes (Coal's witness
/// points), n = (p_b - p_a) / d, J the Jacobian (linear rows) of each point
/// held fixed to its body and d_dot = n'(J_b - J_a) nu. The bias b of
/// d_ddot = n'(J_b - J_a) dnu + b is, by default, n'(a_b - a_a), a the
/// witness points' bias accelerations: d_ddot to first order, the points
/// held to their bodies and n fixed over the cycle. With
/// setExactAcceleration(true) it is exact: with v and w each witness
/// point's velocity and its body's angular velocity,
///   b = d_ddot_twists + n'((a_b - w_b x v_b) - (a_a - w_a x v_a)),
/// d_ddot_twists the second derivative of the distance while both bodies
/// keep their current twists (the witness points sliding on the shapes, the
/// normal turning), by central differences of GJK's distance over 0.1 ms:
/// two more queries per bounded pair, and a term that spikes where the
/// closest features of two polytopes change (an edge for a face), which
/// the first-order bound does not feel.
///
/// A pair that enters d_i approaching faster than xi allows keeps the
/// damping that makes its entry speed admissible (as mc_rtc does) until it
/// leaves d_i: its bound is then feasible from the cycle it appears.
///
/// Cost and size. A pair whose bounding spheres are farther apart than d_i
/// is not queried; the others get Coal's GJK distance (a mesh is its convex
/// hull). The rows are a budget fixed at configuration (setMaximumRows):
/// each cycle the closest pairs within d_i take rows, closest first, and the
/// rows left bound nothing (0 >= -1), so the QP keeps its size and its
/// layout and nothing is allocated. Written on the generalised acceleration.
class CollisionAvoidanceConstraint : public GenericConstraint {
public:
    explicit CollisionAvoidanceConstraint(std::string name);
    ~CollisionAvoidanceConstraint() override;

    /// d_s (m, finite, >= 0; 0.01 by default) and d_i (m, > d_s; 0.05 by
    /// default). orca::Error for a value out of range.
    void setMinimumDistance(double distance);
    double getMinimumDistance() const { return minimum_distance_; }
    void setInfluenceDistance(double distance);
    double getInfluenceDistance() const { return influence_distance_; }
    /// xi (m/s, finite, > 0; 0.5 by default).
    void setDamping(double damping);
    double getDamping() const { return damping_; }
    /// d_ddot's bias exact (true) or to first order (false, the default).
    void setExactAcceleration(bool exact) { exact_acceleration_ = exact; }
    bool isExactAcceleration() const { return exact_acceleration_; }
    /// The row budget (>= 1; 16 by default): at most this many pairs are
    /// bounded in a cycle, the closest.
    void setMaximumRows(int rows);
    int getMaximumRows() const { return maximum_rows_; }

    /// A pair bounded at the last update: its shapes (getShapeName), distance
    /// (m, negative when they overlap), closest points (world), the unit
    /// normal n from the first to the second, d_dot (m/s) and the bias
    /// b of d_ddot = (its row) dnu + b.
    struct BoundedPair {
        int first = -1, second = -1;
        double distance = std::numeric_limits<double>::infinity();
        Eigen::Vector3d first_point = Eigen::Vector3d::Zero(), second_point = Eigen::Vector3d::Zero();
        Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
        double rate = 0.0;
        double bias_acceleration = 0.0;
    };
    /// The pairs bounded at the last update, one per row from the first,
    /// closest first; at most getMaximumRows().
    const std::vector<BoundedPair>& getBoundedPairs() const { return bounded_; }
    /// The smallest distance over the pairs queried at the last update
    /// (+inf when every pair's bounding spheres were beyond d_i).
    double getSmallestDistance() const { return smallest_distance_; }
    /// The pairs checked, and the shapes they are made of.
    int getNumberOfPairs() const;
    int getNumberOfShapes() const;
    const std::string& getShapeName(int shape) const;
    /// The robot frame a shape is fixed to; empty for a world obstacle.
    const std::string& getShapeFrame(int shape) const;
    /// The names of the two shapes of each checked pair.
    std::vector<std::pair<std::string, std::string>> getPairNames() const;

protected:
    /// The shapes and pairs of this constraint, made by a derived class in
    /// buildScene() (configuration time: may allocate and throw).
    collision::CollisionScene& scene();
    const collision::CollisionScene& scene() const;
    /// Fills the scene for the robot: called when the robot is given, and
    /// again (through rebuildScene) when a derived class's setting changes.
    virtual void buildScene(collision::CollisionScene& scene) = 0;
    /// Rebuilds the scene now if the robot is known (at the next resize otherwise).
    void rebuildScene();
    /// setting = value, then rebuildScene(); a rebuild that throws (a link
    /// the robot lacks, a file that cannot be read) leaves the setting as it was.
    template <class Setting>
    void changeScene(Setting& setting, Setting value)
    {
        Setting previous = std::move(setting);
        setting = std::move(value);
        try {
            rebuildScene();
        } catch (...) {
            setting = std::move(previous);
            throw;
        }
    }
    /// The robot's collision geometries, read once per robot (every pair
    /// restored on each call).
    collision::RobotGeometry& robotGeometry();

private:
    void onResize() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;
    /// Row `row` of C, n'(J_b - J_a), and the rate and bias of pair k.
    void differentiate(int k, int row, BoundedPair& pair);

    std::unique_ptr<collision::CollisionScene> scene_;
    std::unique_ptr<collision::RobotGeometry> geometry_;
    const robot::RobotModel* geometry_robot_ = nullptr;
    const robot::RobotModel* scene_robot_ = nullptr; ///< the robot the scene was built for
    double minimum_distance_ = 0.01, influence_distance_ = 0.05, damping_ = 0.5;
    int maximum_rows_ = 16;
    bool exact_acceleration_ = false;
    std::vector<BoundedPair> bounded_;
    double smallest_distance_ = std::numeric_limits<double>::infinity();
    Eigen::MatrixXd jacobian_a_, jacobian_b_; ///< 6 x nv, at the witness points
};

} // namespace orca::constraint
