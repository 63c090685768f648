#include <orca/common/Error.h>
#include <orca/trajectory/MinJerkTrajectory.h>

#include <algorithm>
#include <cmath>

namespace orca::trajectory {

MinJerkTrajectory::MinJerkTrajectory(const Eigen::VectorXd& start, const Eigen::VectorXd& end, double duration)
    : start_(start)
    , end_(end)
    , duration_(duration)
{
    if (start.size() != end.size())
        throw Error("MinJerkTrajectory: start has size " + std::to_string(start.size()) + ", end has size " +
                    std::to_string(end.size()) + ", expected equal sizes");
    if (!(duration > 0.0) || !std::isfinite(duration))
        throw Error("MinJerkTrajectory: duration is " + std::to_string(duration) + " s, expected a finite value > 0");
    if (!start.allFinite() || !end.allFinite())
        throw Error("MinJerkTrajectory: start and end must be finite");
}

void MinJerkTrajectory::timeScaling(double t, double duration, double& s, double& ds, double& dds)
{
    const double u = std::clamp(t / duration, 0.0, 1.0);
    const double u2 = u * u, u3 = u2 * u;
    s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
    ds = 30.0 * u2 * (1.0 - 2.0 * u + u2) / duration;
    dds = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (duration * duration);
}

void MinJerkTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> position, Eigen::Ref<Eigen::VectorXd> velocity,
                                 Eigen::Ref<Eigen::VectorXd> acceleration) const
{
    double s, ds, dds;
    timeScaling(t, duration_, s, ds, dds);
    position = start_ + s * (end_ - start_);
    velocity = ds * (end_ - start_);
    acceleration = dds * (end_ - start_);
}

Eigen::VectorXd MinJerkTrajectory::position(double t) const
{
    Eigen::VectorXd p(start_.size()), v(start_.size()), a(start_.size());
    evaluate(t, p, v, a);
    return p;
}

} // namespace orca::trajectory
