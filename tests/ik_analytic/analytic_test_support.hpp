#pragma once
// The bench robots as IkProblems and ScrewChains, and the bench's IK queries, for the tests of
// the closed-form solver and its families.

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/plugins/ik_analytic/screw_chain.hpp>

#include <VirtualRobot/XML/RobotIO.h>

#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace simox::test
{

/// A file of ../shared/bench; tests skip when it is missing with SIMOX_REQUIRE_SHARED("bench/...").
inline std::string benchFile(const std::string& relative) { return sharedPath("bench/" + relative).string(); }

/// A bench robot (robots/panda.xml, robots/ur5.xml) with its "Arm" node set, ready to make
/// IkProblems from.
struct BenchArm
{
    std::shared_ptr<const model::RobotModel> model;
    std::unique_ptr<model::RobotData> data;
    kinematics::JointGroup group;
    model::NodeIndex tcp = model::kNoIndex;

    explicit BenchArm(const std::string& xml)
    {
        VirtualRobot::RobotIO::LoadOptions options;
        options.description = VirtualRobot::RobotIO::eStructure;
        options.warnings = [](const Warning&) {};
        model = VirtualRobot::RobotIO::loadRobotModel(xml, options);
        const model::NodeSetSpec* set = model->findNodeSet("Arm");
        if (!set)
            throw std::runtime_error(xml + " has no node set 'Arm'");
        group = kinematics::JointGroup(*model, set->nodes);
        tcp = set->tcp;
        data = std::make_unique<model::RobotData>(*model);
    }

    /// The problem of reaching `target` from `seed` with the bench's tolerances.
    ik::IkProblem problem(const Pose& target, const Eigen::VectorXd& seed) const
    {
        ik::IkProblem p = ik::makeIkProblem(*model, *data, group.nodes, tcp, target);
        p.seed = seed;
        p.positionTolerance = 0.1;
        p.orientationTolerance = 1e-3;
        p.maxIterations = 500;
        return p;
    }

    /// The engine's own forward kinematics (no limits applied), the reference for every check.
    Pose forward(const Eigen::VectorXd& q) const
    {
        model::RobotData d = *data;
        d.enforceJointLimits = false;
        group.setValues(*model, d, q);
        return d.globalPose(tcp);
    }

    ik::ScrewChain screwChain() const
    {
        return ik::extractScrewChain(problem(Pose::Identity(), Eigen::VectorXd::Zero(group.size())));
    }
};

/// One row of queries/ik_<arm>.csv: target pose, seed, and the configuration the target came from.
struct BenchIkQuery
{
    Pose target = Pose::Identity();
    Eigen::VectorXd seed, reference;
};

inline std::vector<BenchIkQuery> readBenchIkQueries(const std::string& csv, Eigen::Index dof, std::size_t limit = 0)
{
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line); // header
    std::vector<BenchIkQuery> out;
    while (std::getline(in, line) && (limit == 0 || out.size() < limit))
    {
        std::vector<double> v;
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');)
            v.push_back(std::stod(cell));
        if (static_cast<Eigen::Index>(v.size()) != 7 + 2 * dof)
            throw std::runtime_error(csv + ": expected " + std::to_string(7 + 2 * dof) + " cells per row");
        BenchIkQuery q;
        q.target.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
        q.target.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
        q.seed = Eigen::Map<const Eigen::VectorXd>(v.data() + 7, dof);
        q.reference = Eigen::Map<const Eigen::VectorXd>(v.data() + 7 + dof, dof);
        out.push_back(q);
    }
    return out;
}

} // namespace simox::test
