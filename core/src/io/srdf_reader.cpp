// SRDF (MoveIt's semantic robot description) applied to a URDF robot: groups -> node sets, group
// states -> the node set's configurations (and an end effector group's preshapes), end effectors,
// virtual joints -> the root's joint, disabled collision pairs -> the nodes' ignore lists (so
// collision checks and planning skip them).

#include "model_readers.hpp"
#include "xml_reading.hpp"

#include <simox/core/input_file.hpp>
#include <simox/core/exception.hpp>
#include <simox/model/robot_model.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace simox::io::detail
{
namespace fs = std::filesystem;
using simox::model::RobotModelBuilder;

namespace
{
class SrdfReader
{
public:
    SrdfReader(RobotModelBuilder& builder, const std::vector<std::pair<std::string, std::string>>& jointNodes,
               const std::vector<std::pair<std::string, std::string>>& jointParents, const LoadOptions& options)
        : builder_(builder), options_(options)
    {
        for (const auto& [joint, child] : jointNodes)
            childOfJoint_[joint] = child;
        for (const auto& [joint, parent] : jointParents)
            parentOfLink_[childOfJoint_[joint]] = parent;
        for (RobotModelBuilder::NodeEntry& n : builder_.nodes())
            nodeByName_[n.node.name] = &n;
    }

    void read(const simox::xml::Document& document)
    {
        const Element* robot = nullptr;
        for (const auto& e : document.documentNode().children())
            if (e->name() == "robot")
                robot = e.get();
        if (!robot)
            throw simox::Exception(document.file(), 1, "not an SRDF file: expected a <robot> element");
        for (const auto& cp : robot->children())
            if (cp->name() == "group")
                groups_[requireAttribute(*cp, "name").value] = cp.get();
            else if (cp->name() == "virtual_joint")
                addVirtualJoint(*cp);
            else if (cp->name() == "passive_joint")
            {
                const std::string node = jointNode(*cp, requireAttribute(*cp, "name").value);
                if (!node.empty())
                    passive_.insert(node);
            }
        for (const auto& cp : robot->children())
            if (cp->name() == "group_state")
                addGroupState(*cp);
        for (const auto& cp : robot->children())
        {
            const Element& c = *cp;
            if (c.name() == "group")
                addGroup(c);
            else if (c.name() == "end_effector")
                addEndEffector(c);
            else if (c.name() == "disable_collisions")
                disable(c);
        }
    }

private:
    /// The joint from the world frame to the root link: a floating or planar one is carried by
    /// the root link's node (a free or planar joint named like the virtual joint), so that IK and
    /// node sets can move the base; a fixed one is the base pose. A group that names it means
    /// the root link.
    void addVirtualJoint(const Element& e)
    {
        const std::string name = requireAttribute(e, "name").value;
        const std::string child = requireAttribute(e, "child_link").value;
        const Attribute& type = requireAttribute(e, "type");
        if (type.value != "fixed" && type.value != "floating" && type.value != "planar")
            fail(e, type, "SRDF virtual joint '" + name + "' has type '" + type.value +
                              "' (expected fixed, floating or planar)");
        if (!haveLink(e, child))
            return;
        childOfJoint_[name] = child;
        if (type.value == "fixed")
            return;
        if (child != builder_.rootName())
        {
            warn(options_.warnings, e, "SRDF virtual joint '" + name + "': child link '" + child +
                                           "' is not the URDF's root link '" + builder_.rootName() + "': ignored");
            return;
        }
        simox::model::Joint& joint = nodeByName_[child]->node.joint;
        joint = simox::model::Joint{};
        joint.name = name;
        joint.type = type.value == "floating" ? simox::model::JointType::Free : simox::model::JointType::Planar;
        joint.axis = Eigen::Vector3d::UnitZ(); // MoveIt's planar virtual joint moves in the x-y plane
        joint.limits = {0.0, 0.0, false};
    }

    /// The node a joint or link name of the SRDF means; "" (with a warning) when there is none.
    std::string jointNode(const Element& e, const std::string& joint)
    {
        auto it = childOfJoint_.find(joint);
        if (it != childOfJoint_.end())
            return it->second;
        warn(options_.warnings, e, "SRDF: the URDF has no joint '" + joint + "': ignored");
        return "";
    }
    bool haveLink(const Element& e, const std::string& link)
    {
        if (nodeByName_.count(link))
            return true;
        warn(options_.warnings, e, "SRDF: the URDF has no link '" + link + "': ignored");
        return false;
    }

    void collect(const Element& group, std::vector<std::string>& nodes, std::string& root, std::string& tip,
                 std::set<std::string>& visiting)
    {
        const std::string name = requireAttribute(group, "name").value;
        if (!visiting.insert(name).second)
            fail(group, "SRDF group '" + name + "' contains itself");
        auto add = [&](const std::string& n) {
            if (!n.empty() && std::find(nodes.begin(), nodes.end(), n) == nodes.end())
                nodes.push_back(n);
        };
        for (const auto& cp : group.children())
        {
            const Element& c = *cp;
            if (c.name() == "joint")
                add(jointNode(c, requireAttribute(c, "name").value));
            else if (c.name() == "link")
            {
                const std::string l = requireAttribute(c, "name").value;
                if (haveLink(c, l))
                    add(l);
            }
            else if (c.name() == "chain")
            {
                const std::string base = requireAttribute(c, "base_link").value;
                const std::string tipLink = requireAttribute(c, "tip_link").value;
                if (!haveLink(c, base) || !haveLink(c, tipLink))
                    continue;
                std::vector<std::string> path;
                for (std::string at = tipLink; at != base;)
                {
                    path.push_back(at);
                    auto p = parentOfLink_.find(at);
                    if (p == parentOfLink_.end())
                        fail(c, "SRDF chain: link '" + base + "' is not an ancestor of '" + tipLink + "'");
                    at = p->second;
                }
                std::reverse(path.begin(), path.end());
                for (const std::string& n : path)
                    add(n);
                if (root.empty())
                    root = base;
                tip = tipLink;
            }
            else if (c.name() == "group")
            {
                const std::string sub = requireAttribute(c, "name").value;
                auto it = groups_.find(sub);
                if (it == groups_.end())
                    fail(c, "SRDF group '" + name + "' includes group '" + sub + "', which the SRDF does not define");
                collect(*it->second, nodes, root, tip, visiting);
            }
        }
        visiting.erase(name);
    }

    void addGroup(const Element& e)
    {
        RobotModelBuilder::NodeSetEntry set;
        set.name = requireAttribute(e, "name").value;
        set.sourceFile = e.file();
        set.sourceLine = e.line();
        std::set<std::string> visiting;
        collect(e, set.nodeNames, set.kinematicRoot, set.tcp, visiting);
        // A chain's base and tip are the set's kinematic root and TCP only when the group is that
        // one chain (a group of several parts has no single chain; the robot's root and last node).
        if (!(e.children().size() == 1 && e.children().front()->name() == "chain"))
            set.kinematicRoot.clear(), set.tcp.clear();
        // Passive joints are not actuated: left out of a group with other joints, so that an IK
        // or a planner on the node set does not move them. A group of passive joints only keeps
        // them (PR2's "base", its passive planar virtual joint), or it would mean nothing.
        const auto active = std::remove_if(set.nodeNames.begin(), set.nodeNames.end(),
                                           [&](const std::string& n) { return passive_.count(n) > 0; });
        if (active != set.nodeNames.begin())
            set.nodeNames.erase(active, set.nodeNames.end());
        if (set.nodeNames.empty())
        {
            warn(options_.warnings, e, "SRDF group '" + set.name + "' has no node of the URDF: no node set");
            return;
        }
        if (auto states = states_.find(set.name); states != states_.end())
            set.configurations = states->second;
        builder_.addNodeSet(std::move(set));
    }

    void addEndEffector(const Element& e)
    {
        RobotModelBuilder::EndEffectorEntry eef;
        eef.name = requireAttribute(e, "name").value;
        eef.sourceFile = e.file();
        eef.sourceLine = e.line();
        const std::string parent = requireAttribute(e, "parent_link").value;
        if (!haveLink(e, parent))
            return;
        eef.base = parent;
        eef.tcp = parent;
        const std::string group = requireAttribute(e, "group").value;
        auto it = groups_.find(group);
        if (it == groups_.end())
            fail(e, "SRDF end effector '" + eef.name + "': no group '" + group + "'");
        std::vector<std::string> nodes;
        std::string root, tip;
        std::set<std::string> visiting;
        collect(*it->second, nodes, root, tip, visiting);
        RobotModelBuilder::EndEffectorEntry::Actor actor;
        actor.name = eef.name;
        for (const std::string& n : nodes)
        {
            if (nodeByName_.at(n)->node.joint.isMovable())
                actor.nodes.push_back({n, 1.0, simox::model::ConsiderAll});
            else
                eef.statics.push_back(n);
        }
        if (!actor.nodes.empty())
            eef.actors.push_back(std::move(actor));
        eef.preshapes = states_[group];
        builder_.addEndEffector(std::move(eef));
    }

    void addGroupState(const Element& e)
    {
        const std::string group = requireAttribute(e, "group").value;
        simox::model::ConfigurationSpec config;
        config.name = requireAttribute(e, "name").value;
        for (const auto& cp : e.children())
        {
            if (cp->name() != "joint")
                continue;
            const std::string node = jointNode(*cp, requireAttribute(*cp, "name").value);
            if (node.empty())
                continue;
            if (simox::model::isMultiDof(nodeByName_.at(node)->node.joint.type))
            {
                warn(options_.warnings, *cp, "SRDF group state '" + config.name + "': joint '" +
                                                 requireAttribute(*cp, "name").value +
                                                 "' has several values; a configuration holds one per joint: left out");
                continue;
            }
            const std::vector<double> v = parseNumbers(*cp, requireAttribute(*cp, "value"), 1);
            const bool prismatic = nodeByName_.at(node)->node.joint.type == simox::model::JointType::Prismatic;
            config.values.emplace_back(node, v[0] * (prismatic ? 1000.0 : 1.0));
        }
        // Kept with the group's node set (addGroup) and, for an end effector's group, as its
        // preshapes (addEndEffector).
        states_[group].push_back(std::move(config));
    }

    void disable(const Element& e)
    {
        const std::string a = requireAttribute(e, "link1").value;
        const std::string b = requireAttribute(e, "link2").value;
        if (!haveLink(e, a) || !haveLink(e, b))
            return;
        std::vector<std::string>& ignored = nodeByName_[a]->node.physics.ignoreCollision;
        if (std::find(ignored.begin(), ignored.end(), b) == ignored.end())
            ignored.push_back(b);
    }

    RobotModelBuilder& builder_;
    const LoadOptions& options_;
    std::map<std::string, std::string> childOfJoint_;
    std::map<std::string, std::string> parentOfLink_;
    std::map<std::string, RobotModelBuilder::NodeEntry*> nodeByName_;
    std::map<std::string, const Element*> groups_;
    std::set<std::string> passive_; ///< nodes of <passive_joint>s
    std::map<std::string, std::vector<simox::model::ConfigurationSpec>> states_;
};
} // namespace

void applySrdf(const fs::path& file, RobotModelBuilder& builder,
               const std::vector<std::pair<std::string, std::string>>& jointNodes,
               const std::vector<std::pair<std::string, std::string>>& jointParents, const LoadOptions& options)
{
    if (const std::string why = simox::whyNotARegularFile(file); !why.empty())
        throw simox::Exception(file.string(), 0, "cannot open SRDF file: " + why);
    const simox::xml::Document document = simox::xml::Document::parseFile(file.string());
    SrdfReader(builder, jointNodes, jointParents, options).read(document);
}

} // namespace simox::io::detail
