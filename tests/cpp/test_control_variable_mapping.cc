#include <orca/common/Error.h>
#include <orca/formulation/ControlVariableMapping.h>

#include <gtest/gtest.h>

using orca::optim::ControlVariable;
using orca::optim::ControlVariableMapping;

// X = [ dnu_fb (6) ; dnu_j (ndof) ; tau_fb (6) ; tau_j (ndof) ; w_0 (6) ... w_n (6) ]
TEST(ControlVariableMapping, FloatingBaseLayoutWithWrenches)
{
    ControlVariableMapping m(30, true);
    m.addExternalWrench("left_sole_link");
    m.addExternalWrench("right_sole_link");
    EXPECT_EQ(m.getTotalSize(), 6 + 30 + 6 + 30 + 12);
    EXPECT_EQ(m.getIndex(ControlVariable::FloatingBaseAcceleration), 0);
    EXPECT_EQ(m.getSize(ControlVariable::FloatingBaseAcceleration), 6);
    EXPECT_EQ(m.getIndex(ControlVariable::JointAcceleration), 6);
    EXPECT_EQ(m.getSize(ControlVariable::JointAcceleration), 30);
    EXPECT_EQ(m.getIndex(ControlVariable::GeneralisedAcceleration), 0);
    EXPECT_EQ(m.getSize(ControlVariable::GeneralisedAcceleration), 36);
    EXPECT_EQ(m.getIndex(ControlVariable::FloatingBaseWrench), 36);
    EXPECT_EQ(m.getSize(ControlVariable::FloatingBaseWrench), 6);
    EXPECT_EQ(m.getIndex(ControlVariable::JointTorque), 42);
    EXPECT_EQ(m.getSize(ControlVariable::JointTorque), 30);
    EXPECT_EQ(m.getIndex(ControlVariable::GeneralisedTorque), 36);
    EXPECT_EQ(m.getSize(ControlVariable::GeneralisedTorque), 36);
    EXPECT_EQ(m.getIndex(ControlVariable::ExternalWrenches), 72);
    EXPECT_EQ(m.getSize(ControlVariable::ExternalWrenches), 12);
    EXPECT_EQ(m.getIndex(ControlVariable::ExternalWrench, 0), 72);
    EXPECT_EQ(m.getIndex(ControlVariable::ExternalWrench, 1), 78);
    EXPECT_EQ(m.getSize(ControlVariable::ExternalWrench, 1), 6);
    EXPECT_EQ(m.getSize(ControlVariable::X), 84);
    EXPECT_EQ(m.getSize(ControlVariable::None), 0);
    EXPECT_THROW(m.getSegment(ControlVariable::ExternalWrench, 2), orca::Error);
    EXPECT_THROW(m.getSegment(ControlVariable::Composite), orca::Error);
}

TEST(ControlVariableMapping, FixedBaseHasNoFloatingBaseParts)
{
    ControlVariableMapping m(7, false);
    EXPECT_EQ(m.getTotalSize(), 14);
    EXPECT_EQ(m.getSize(ControlVariable::FloatingBaseAcceleration), 0);
    EXPECT_EQ(m.getSize(ControlVariable::FloatingBaseWrench), 0);
    EXPECT_EQ(m.getIndex(ControlVariable::JointAcceleration), 0);
    EXPECT_EQ(m.getIndex(ControlVariable::JointTorque), 7);
    EXPECT_EQ(m.getSize(ControlVariable::ExternalWrenches), 0);
}

TEST(ControlVariableMapping, AnyNumberOfWrenchesAndRemoval)
{
    ControlVariableMapping m(12, true);
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(m.addExternalWrench("foot_" + std::to_string(i)), i);
    EXPECT_EQ(m.getTotalSize(), 2 * 18 + 30);
    m.removeExternalWrench(1);
    EXPECT_EQ(m.getNumberOfExternalWrenches(), 4);
    EXPECT_EQ(m.getExternalWrenchFrames()[1], "foot_2");
    EXPECT_EQ(m.getIndex(ControlVariable::ExternalWrench, 3), 36 + 18);
    EXPECT_THROW(m.removeExternalWrench(4), orca::Error);
}
