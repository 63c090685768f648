#include <orca/common/Error.h>
#include <orca/formulation/ControlVariableMapping.h>

namespace orca::optim {

namespace {
constexpr int kWrenchSize = 6;
constexpr int kFloatingBaseSize = 6;
} // namespace

ControlVariableMapping::ControlVariableMapping(int ndof, bool floating_base)
{
    resize(ndof, floating_base);
}

void ControlVariableMapping::resize(int ndof, bool floating_base)
{
    if (ndof < 0)
        throw Error("ControlVariableMapping: number of degrees of freedom is " + std::to_string(ndof) +
                    ", expected >= 0");
    ndof_ = ndof;
    floating_base_size_ = floating_base ? kFloatingBaseSize : 0;
}

int ControlVariableMapping::addExternalWrench(const std::string& frame)
{
    wrench_frames_.push_back(frame);
    return getNumberOfExternalWrenches() - 1;
}

void ControlVariableMapping::removeExternalWrench(int index)
{
    if (index < 0 || index >= getNumberOfExternalWrenches())
        throw Error("ControlVariableMapping: no external wrench " + std::to_string(index) + " (there are " +
                    std::to_string(getNumberOfExternalWrenches()) + ")");
    wrench_frames_.erase(wrench_frames_.begin() + index);
}

int ControlVariableMapping::getTotalSize() const
{
    return 2 * (floating_base_size_ + ndof_) + kWrenchSize * getNumberOfExternalWrenches();
}

Segment ControlVariableMapping::getSegment(ControlVariable variable, int wrench_index) const
{
    const int nv = floating_base_size_ + ndof_;
    const int wrenches_start = 2 * nv;
    switch (variable) {
    case ControlVariable::X: return {0, getTotalSize()};
    case ControlVariable::GeneralisedAcceleration: return {0, nv};
    case ControlVariable::FloatingBaseAcceleration: return {0, floating_base_size_};
    case ControlVariable::JointAcceleration: return {floating_base_size_, ndof_};
    case ControlVariable::GeneralisedTorque: return {nv, nv};
    case ControlVariable::FloatingBaseWrench: return {nv, floating_base_size_};
    case ControlVariable::JointTorque: return {nv + floating_base_size_, ndof_};
    case ControlVariable::ExternalWrenches:
        return {wrenches_start, kWrenchSize * getNumberOfExternalWrenches()};
    case ControlVariable::ExternalWrench:
        if (wrench_index < 0 || wrench_index >= getNumberOfExternalWrenches())
            throw Error("ControlVariableMapping: ExternalWrench index " + std::to_string(wrench_index) +
                        " out of range, X holds " + std::to_string(getNumberOfExternalWrenches()) +
                        " external wrenches");
        return {wrenches_start + kWrenchSize * wrench_index, kWrenchSize};
    case ControlVariable::None: return {0, 0};
    case ControlVariable::Composite:
        throw Error("ControlVariableMapping: a Composite variable has one segment per part; ask for each part");
    }
    throw Error("ControlVariableMapping: unknown control variable");
}

} // namespace orca::optim
