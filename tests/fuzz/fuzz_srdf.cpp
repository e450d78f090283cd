// Fuzz harness: the SRDF reader (core/src/io/srdf_reader.cpp), applied to a URDF robot the way
// loadRobotModel applies it (LoadOptions::srdf): a fixed four-link arm with a gripper (written
// once to a scratch folder), the input as its SRDF. The robot built must give a RobotData (its
// node sets and end effectors name nodes that exist).

#include "fuzz_support.hpp"

#include <simox/io/load_options.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/model/robot_data.hpp>

namespace
{

// Links base, l1..l3, hand, two fingers; joints j1..j3 (revolute), j_hand (fixed), f1, f2
// (prismatic): every kind of SRDF element has something to name (the corpus in
// tests/fuzz/corpus/srdf/ uses these names).
const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="l1"><collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision></link>
  <link name="l2"><collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision></link>
  <link name="l3"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="hand"/>
  <link name="finger1"/>
  <link name="finger2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j_hand" type="fixed"><parent link="l3"/><child link="hand"/><origin xyz="0 0 0.05"/></joint>
  <joint name="f1" type="prismatic"><parent link="hand"/><child link="finger1"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="f2" type="prismatic"><parent link="hand"/><child link="finger2"/>
    <axis xyz="-1 0 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
</robot>
)";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::filesystem::path urdf = simox::fuzz::ScratchDir::write("arm.urdf", kArm);
    static const simox::io::LoadOptions options = [] {
        simox::io::LoadOptions out;
        out.robotDescription = simox::io::RobotDescription::Structure;
        out.srdf = simox::fuzz::ScratchDir::get() / "fuzz.srdf";
        out.warnings = simox::fuzz::quietWarnings();
        return out;
    }();
    const std::filesystem::path srdf = simox::fuzz::ScratchDir::write("fuzz.srdf", simox::fuzz::asString(data, size));
    simox::fuzz::runGuarded("fuzz_srdf", srdf.string(), [&] {
        const auto robot = simox::io::loadRobotModel(urdf, options);
        const simox::model::RobotData state(*robot);
        (void)state;
    });
    return 0;
}
