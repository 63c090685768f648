#pragma once

#include <orca/formulation/ControlVariable.h>

#include <string>
#include <vector>

namespace orca::optim {

/// A contiguous run of columns of X.
struct Segment {
    int start = 0;
    int size = 0;

    bool operator==(const Segment& other) const { return start == other.start && size == other.size; }
    bool operator!=(const Segment& other) const { return !(*this == other); }
};

/// Where each control variable sits in the optimisation vector
///   X = [ dnu_fb (nfb) ; dnu_j (ndof) ; tau_fb (nfb) ; tau_j (ndof) ; w_0 (6) ... w_n (6) ]
/// with nfb = 6 for a floating base and 0 for a fixed one. Each external
/// wrench is a 6-D [force; torque] applied at the origin of its frame and
/// expressed in world-aligned axes.
class ControlVariableMapping {
public:
    ControlVariableMapping() = default;
    ControlVariableMapping(int ndof, bool floating_base);

    void resize(int ndof, bool floating_base);

    /// Adds a wrench at `frame` at the end of X and returns its index.
    int addExternalWrench(const std::string& frame);
    /// Removes wrench `index`; the wrenches after it move down by one.
    void removeExternalWrench(int index);
    int getNumberOfExternalWrenches() const { return static_cast<int>(wrench_frames_.size()); }
    const std::vector<std::string>& getExternalWrenchFrames() const { return wrench_frames_; }

    int getNrOfDegreesOfFreedom() const { return ndof_; }
    bool isFloatingBase() const { return floating_base_size_ > 0; }
    /// Size of X.
    int getTotalSize() const;

    /// First column and size of `variable` in X. `wrench_index` picks the
    /// wrench for ControlVariable::ExternalWrench and is ignored otherwise.
    /// Throws orca::Error for Composite (use its segments) or a bad index.
    Segment getSegment(ControlVariable variable, int wrench_index = -1) const;
    int getIndex(ControlVariable variable, int wrench_index = -1) const
    {
        return getSegment(variable, wrench_index).start;
    }
    int getSize(ControlVariable variable, int wrench_index = -1) const
    {
        return getSegment(variable, wrench_index).size;
    }

private:
    int ndof_ = 0;
    int floating_base_size_ = 0;
    std::vector<std::string> wrench_frames_;
};

} // namespace orca::optim
