#include <orca/common/Error.h>
#include <orca/constraint/Contact.h>
#include <orca/locomotion/WalkingController.h>
#include <orca/robot/RobotModel.h>
#include <orca/servo/CartesianAccelerationPID.h>
#include <orca/task/CartesianTask.h>
#include <orca/task/CoMTask.h>
#include <orca/trajectory/MinJerkTrajectory.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace orca::locomotion {

namespace {

using Point = Eigen::Vector2d;

double cross(const Point& o, const Point& a, const Point& b)
{
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// The convex hull of up to 8 points, counter-clockwise, into `hull`;
/// returns its size (Andrew's monotone chain, no allocation).
int convexHull(std::array<Point, 8> points, int count, std::array<Point, 16>& hull)
{
    std::sort(points.begin(), points.begin() + count,
              [](const Point& a, const Point& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    int k = 0;
    for (int i = 0; i < count; hull[k++] = points[i++])
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
            --k;
    for (int i = count - 1, lower = k + 1; i > 0; hull[k++] = points[--i])
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0.0)
            --k;
    return k - 1;
}

/// p, or the nearest point of the convex polygon when p is outside it.
Point projectOnPolygon(const Point& p, const std::array<Point, 16>& polygon, int size)
{
    bool inside = true;
    double best = std::numeric_limits<double>::infinity();
    Point nearest = p;
    for (int i = 0; i < size; ++i) {
        const Point& a = polygon[i];
        const Point& b = polygon[(i + 1) % size];
        if (cross(a, b, p) < 0.0)
            inside = false;
        const Point edge = b - a;
        const double s = std::clamp((p - a).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
        const Point on = a + s * edge;
        if ((p - on).squaredNorm() < best) {
            best = (p - on).squaredNorm();
            nearest = on;
        }
    }
    return inside ? p : nearest;
}

double yawOf(const Eigen::Matrix4d& pose) { return std::atan2(pose(1, 0), pose(0, 0)); }

/// How far a replanned ZMP may be outside the feet (m).
constexpr double kSupportTolerance = 1e-3;

} // namespace

WalkingController::WalkingController(Parts parts) : parts_(std::move(parts))
{
    if (!parts_.com || !parts_.left_foot || !parts_.right_foot || !parts_.left_contact || !parts_.right_contact)
        throw Error("walking controller: the CoM task, both feet's Cartesian tasks and both contacts are needed");
    for (const auto& foot : {parts_.left_foot, parts_.right_foot})
        if (!foot->servoController())
            throw Error("walking controller: the foot task '" + foot->getName() + "' has no servo");
    if (parts_.torso && !parts_.torso->servoController())
        throw Error("walking controller: the torso task '" + parts_.torso->getName() + "' has no servo");
}

std::shared_ptr<task::CartesianTask> WalkingController::footTask(Side side) const
{
    return side == Side::Left ? parts_.left_foot : parts_.right_foot;
}

std::shared_ptr<constraint::Contact> WalkingController::contact(Side side) const
{
    return side == Side::Left ? parts_.left_contact : parts_.right_contact;
}

void WalkingController::setDcmGain(double gain)
{
    if (!(gain == 0.0 || (gain > 1.0 && std::isfinite(gain))))
        throw Error("walking controller: DCM gain " + std::to_string(gain) + ", expected > 1 (or 0: no feedback)");
    dcm_gain_ = gain;
}

void WalkingController::walk(const FootstepPlan& plan, const WalkTiming& timing, double lift, double start_time)
{
    if (planned_ && isWalking(start_time))
        throw Error("walking controller: a walk is under way until " +
                    std::to_string(start_time_ + pattern_.schedule().duration()) + " s");
    planFromRest(plan, timing, lift, start_time);
}

void WalkingController::planFromRest(const FootstepPlan& plan, const WalkTiming& timing, double lift,
                                     double start_time)
{
    if (plan.size() < 1)
        throw Error("walking controller: a plan of no step");
    const auto& robot = parts_.com->robot();
    const WalkSchedule schedule(plan.size(), timing);
    std::vector<SwingTrajectory> swings;
    appendSwings(plan, 0, lift, timing.single_support, swings);
    pattern_ = DcmComPattern(plan, schedule, robot.getCenterOfMassPosition(), -robot.getGravity().z());
    plan_ = plan;
    swings_ = std::move(swings);
    lift_ = lift;
    start_time_ = start_time;
    for (int side = 0; side < 2; ++side)
        sole_rectangle_[side] = contact(side == 0 ? Side::Left : Side::Right)->getContactRectangle();
    phase_index_ = -1;
    released_step_ = -1;
    planned_ = true;
}

void WalkingController::appendSwings(const FootstepPlan& plan, int first, double lift, double duration,
                                     std::vector<SwingTrajectory>& swings)
{
    for (int k = first; k < plan.size(); ++k) {
        const Side side = plan.steps()[k].side;
        swings.emplace_back(plan.footAfter(side, k), plan.steps()[k].pose, lift, duration);
    }
}

bool WalkingController::isWalking(double t) const
{
    return planned_ && t - start_time_ < pattern_.schedule().duration();
}

int WalkingController::stepsKept(double t) const
{
    if (!planned_)
        throw Error("walking controller: no walk planned");
    return pattern_.schedule().stepsKept(t - start_time_);
}

FootstepPlan WalkingController::nextWalk(double t, int steps, double length, double width, double turn) const
{
    const int kept = stepsKept(t);
    const Side first = kept > 0 ? other(plan_.steps()[kept - 1].side) : plan_.steps()[0].side;
    return FootstepPlan::walk(plan_.footAfter(Side::Left, kept), plan_.footAfter(Side::Right, kept), steps, length,
                              width, turn, first);
}

void WalkingController::replace(const FootstepPlan& plan, double t)
{
    if (!isWalking(t))
        throw Error("walking controller: no walk under way at " + std::to_string(t) + " s to replace");
    const double local = t - start_time_;
    if (local <= 0.0) { // not started: planned anew from the same state
        const WalkTiming timing = pattern_.schedule().timing();
        planFromRest(plan, timing, lift_, start_time_);
        return;
    }
    const int kept = stepsKept(t);
    const FootstepPlan spliced = plan_.followedBy(kept, plan);
    if (released_step_ >= kept && (spliced.size() == kept || spliced.steps()[kept].side != plan_.steps()[kept].side))
        throw Error("walking controller: step " + std::to_string(kept) +
                    "'s foot is being released already: the new plan must step with it first");
    const WalkSchedule schedule = pattern_.schedule().replacedAt(local, plan.size(), pattern_.schedule().timing());
    // The ZMP moved in the phase under way (sooner) or else in the next one,
    // as long as it stays in the feet's support.
    const auto& phases = schedule.phases();
    const auto current = &schedule.phaseAt(local) - phases.data();
    const auto& next = phases[std::min<std::size_t>(current + 1, phases.size() - 1)];
    DcmComPattern pattern;
    double outside = std::numeric_limits<double>::infinity(), where = local;
    for (const auto reshaping : {DcmComPattern::Reshaping::PhaseUnderWay, DcmComPattern::Reshaping::NextPhase}) {
        DcmComPattern candidate;
        try {
            candidate = pattern_.continuedAt(local, spliced, schedule, reshaping);
        } catch (const Error&) {
            continue; // no time left in the phase under way, or no next phase
        }
        double at = local;
        const double excess = supportExcess(candidate, spliced, local, next.begin + next.duration, at);
        if (excess < outside) {
            outside = excess;
            where = at;
            pattern = std::move(candidate);
        }
        if (outside <= kSupportTolerance)
            break;
    }
    if (!(outside <= kSupportTolerance))
        throw Error("walking controller: the new plan asks for the ZMP " + std::to_string(1e3 * outside) +
                    " mm outside the feet at " + std::to_string(start_time_ + where) +
                    " s: too far from the walk under way (replace it nearer, or later)");
    std::vector<SwingTrajectory> swings(swings_.begin(), swings_.begin() + kept);
    appendSwings(spliced, kept, lift_, schedule.timing().single_support, swings);
    plan_ = spliced;
    pattern_ = std::move(pattern);
    swings_ = std::move(swings);
}

double WalkingController::supportExcess(const DcmComPattern& pattern, const FootstepPlan& plan, double from,
                                        double to, double& at) const
{
    // Every millisecond: between two of them the ZMP moves less than the
    // tolerance allows.
    const auto& schedule = pattern.schedule();
    DcmComPattern::Sample sample;
    double excess = 0.0;
    for (double tau = from; tau <= to; tau += 0.001) {
        pattern.sample(tau, sample);
        const Eigen::Vector2d zmp = sample.zmp.head<2>();
        const double distance = (clampToSupport(zmp, plan, schedule.phaseAt(tau)) - zmp).norm();
        if (distance > excess) {
            excess = distance;
            at = tau;
        }
    }
    return excess;
}

Eigen::Vector2d WalkingController::clampToSupport(const Eigen::Vector2d& p, const FootstepPlan& plan,
                                                  const WalkSchedule::Phase& phase) const
{
    std::array<Point, 8> corners;
    int count = 0;
    const int done = phase.stepsDone();
    for (const Side side : {Side::Left, Side::Right}) {
        if (phase.kind == WalkSchedule::Kind::Single && side == plan.steps()[phase.step].side)
            continue; // swinging
        const Eigen::Matrix4d& sole = plan.footAfter(side, done);
        const Eigen::Vector4d& r = sole_rectangle_[side == Side::Left ? 0 : 1];
        for (const double x : {r[0], r[1]})
            for (const double y : {r[2], r[3]})
                corners[count++] = (sole * Eigen::Vector4d(x, y, 0.0, 1.0)).head<2>();
    }
    std::array<Point, 16> hull;
    return projectOnPolygon(p, hull, convexHull(corners, count, hull));
}

void WalkingController::drive(const WalkSchedule::Phase& phase, double tau)
{
    if (phase.kind == WalkSchedule::Kind::Single) {
        auto foot = footTask(plan_.steps()[phase.step].side);
        Eigen::Matrix4d pose;
        math::Vector6d velocity, acceleration;
        swings_[phase.step].sample(tau, pose, velocity, acceleration);
        foot->servoController()->setDesired(pose, velocity, acceleration);
    }
}

void WalkingController::update(double t)
{
    if (!planned_)
        return;
    const double local = t - start_time_;
    const auto& schedule = pattern_.schedule();
    const auto& phases = schedule.phases();
    const auto& phase = schedule.phaseAt(local);
    const int index = static_cast<int>(&phase - phases.data());
    while (phase_index_ < index) {
        const auto& entered = phases[++phase_index_];
        if (entered.kind == WalkSchedule::Kind::Single) {
            const Side side = plan_.steps()[entered.step].side;
            contact(side)->deactivate(); // already ramping down, normally
            auto foot = footTask(side);
            foot->servoController()->setDesired(plan_.footAfter(side, entered.step), math::Vector6d::Zero(),
                                                math::Vector6d::Zero());
            foot->activate();
        } else if (entered.kind == WalkSchedule::Kind::Double) {
            const Side side = plan_.steps()[entered.step].side;
            footTask(side)->deactivate();
            contact(side)->activate();
        }
    }
    // Release the next step's foot so that its force is zero at lift-off.
    const int next = index + 1;
    if (next < static_cast<int>(phases.size()) && phases[next].kind == WalkSchedule::Kind::Single &&
        released_step_ < phases[next].step) {
        auto released = contact(plan_.steps()[phases[next].step].side);
        if (local >= phases[next].begin - released->getRampDuration()) {
            released->deactivate();
            released_step_ = phases[next].step;
        }
    }
    drive(phase, std::clamp(local - phase.begin, 0.0, phase.duration));

    // The CoM: the pattern's, with the DCM's error fed back to the ZMP.
    pattern_.sample(local, sample_);
    const auto& robot = parts_.com->robot();
    const Eigen::Vector3d c = robot.getCenterOfMassPosition(), v = robot.getCenterOfMassVelocity();
    const double w = pattern_.omega();
    const Eigen::Vector2d dcm = c.head<2>() + v.head<2>() / w;
    Eigen::Vector2d zmp = sample_.zmp.head<2>();
    if (dcm_gain_ > 0.0)
        zmp = clampToSupport(zmp + dcm_gain_ * (dcm - sample_.dcm.head<2>()), plan_, phase);
    zmp_command_ << zmp, sample_.zmp.z();
    const Eigen::Vector2d acceleration = w * w * (c.head<2>() - zmp);
    parts_.com->setDesired(Eigen::Vector3d(c.x(), c.y(), sample_.com.z()), Eigen::Vector3d(v.x(), v.y(), 0.0),
                           Eigen::Vector3d(acceleration.x(), acceleration.y(), 0.0));

    if (parts_.torso) {
        // The feet's mean heading, turning with the swing (min-jerk): no step
        // in the torso's reference at touch-down.
        const auto heading = [&](int done) {
            const double left = yawOf(plan_.footAfter(Side::Left, done));
            const double right = yawOf(plan_.footAfter(Side::Right, done));
            return right + 0.5 * std::remainder(left - right, 2.0 * M_PI);
        };
        const int done = phase.stepsDone();
        double yaw = heading(done), rate = 0.0, acceleration = 0.0;
        if (phase.kind == WalkSchedule::Kind::Single) {
            const double turn = std::remainder(heading(done + 1) - yaw, 2.0 * M_PI);
            double s, ds, dds;
            trajectory::MinJerkTrajectory::timeScaling(local - phase.begin, phase.duration, s, ds, dds);
            yaw += s * turn;
            rate = ds * turn;
            acceleration = dds * turn;
        }
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        math::Vector6d velocity = math::Vector6d::Zero(), angular = math::Vector6d::Zero();
        velocity[5] = rate;
        angular[5] = acceleration;
        parts_.torso->servoController()->setDesired(pose, velocity, angular);
    }
}

} // namespace orca::locomotion
