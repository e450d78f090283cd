#include <simox/model/robot_model.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <unordered_set>

namespace simox::model
{

NodeIndex RobotModel::findNode(std::string_view name) const
{
    auto it = nodeByName_.find(std::string(name));
    if (it != nodeByName_.end())
        return it->second;
    // URDF and MJCF name joints apart from links: a joint's name finds the node that moves.
    for (NodeIndex n : jointNodes_)
        if (nodes_[static_cast<std::size_t>(n)].joint.name == name)
            return n;
    return kNoIndex;
}

const NodeSetSpec* RobotModel::findNodeSet(std::string_view name) const
{
    for (const NodeSetSpec& s : nodeSets_)
        if (s.name == name)
            return &s;
    return nullptr;
}

const EndEffectorSpec* RobotModel::findEndEffector(std::string_view name) const
{
    for (const EndEffectorSpec& e : endEffectors_)
        if (e.name == name)
            return &e;
    return nullptr;
}

RobotModelBuilder::RobotModelBuilder(std::string type, std::string name, std::string rootName)
    : type_(std::move(type)), name_(std::move(name)), rootName_(std::move(rootName))
{
}

void RobotModelBuilder::setSource(std::string file, int line)
{
    sourceFile_ = std::move(file);
    sourceLine_ = line;
}

namespace
{
using simox::Exception;

[[noreturn]] void fail(const std::string& file, int line, const std::string& message)
{
    throw simox::Exception(file, line, message);
}
} // namespace

std::shared_ptr<const RobotModel> RobotModelBuilder::build(
    const std::function<void(const std::string&, int, const std::string&)>& warn) const
{
    auto warnAt = [&](const std::string& file, int line, const std::string& message) {
        if (warn)
            warn(file, line, message);
    };
    if (nodes_.empty())
        fail(sourceFile_, sourceLine_, "No RobotNodes defined in Robot.");

    // Names -> entry index; duplicates are an error.
    std::unordered_map<std::string, std::size_t> entryByName;
    for (std::size_t i = 0; i < nodes_.size(); ++i)
    {
        const Node& n = nodes_[i].node;
        if (!entryByName.emplace(n.name, i).second)
            fail(n.sourceFile, n.sourceLine, "At least two RobotNodes with name <" + n.name + ">");
    }
    auto rootIt = entryByName.find(rootName_);
    if (rootIt == entryByName.end())
        fail(sourceFile_, sourceLine_, "Could not find root node <" + rootName_ + "> (attribute RootNode)");
    const std::size_t rootEntry = rootIt->second;

    // Parent of each entry, from the <Child> lists.
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::vector<std::size_t> parentOf(nodes_.size(), kNone);
    std::vector<std::vector<std::size_t>> childrenOf(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i)
    {
        const NodeEntry& e = nodes_[i];
        for (std::size_t c = 0; c < e.childNames.size(); ++c)
        {
            const int line = c < e.childLines.size() ? e.childLines[c] : e.node.sourceLine;
            auto it = entryByName.find(e.childNames[c]);
            if (it == entryByName.end())
                fail(e.node.sourceFile, line,
                     "corrupted RobotNode <" + e.node.name + ">: child <" + e.childNames[c] +
                         "> does not exist (element Child, attribute name)");
            const std::size_t child = it->second;
            if (child == i)
                fail(e.node.sourceFile, line, "RobotNode <" + e.node.name + "> lists itself as a child (cycle)");
            if (child == rootEntry)
                fail(e.node.sourceFile, line,
                     "RobotNode <" + e.node.name + "> lists the root node <" + rootName_ +
                         "> as a child (cycle)");
            if (parentOf[child] != kNone)
                fail(e.node.sourceFile, line,
                     "RobotNode <" + e.childNames[c] + "> has two parents: <" + nodes_[parentOf[child]].node.name +
                         "> and <" + e.node.name + ">");
            parentOf[child] = i;
            childrenOf[i].push_back(child);
        }
    }

    // Depth-first preorder from the root; children in the order they were listed.
    std::vector<std::size_t> order;
    order.reserve(nodes_.size());
    std::vector<std::size_t> stack{rootEntry};
    std::vector<char> visited(nodes_.size(), 0);
    while (!stack.empty())
    {
        const std::size_t e = stack.back();
        stack.pop_back();
        visited[e] = 1;
        order.push_back(e);
        for (auto it = childrenOf[e].rbegin(); it != childrenOf[e].rend(); ++it)
            stack.push_back(*it);
    }
    if (order.size() != nodes_.size())
    {
        for (std::size_t i = 0; i < nodes_.size(); ++i)
        {
            if (visited[i])
                continue;
            // Unreached: either its parent chain loops, or it ends at a node without a parent.
            std::vector<char> onChain(nodes_.size(), 0);
            std::size_t k = i;
            while (k != kNone && !onChain[k])
            {
                onChain[k] = 1;
                k = parentOf[k];
            }
            const Node& n = nodes_[i].node;
            if (k != kNone)
                fail(n.sourceFile, n.sourceLine, "cycle in the kinematic tree through RobotNode <" +
                                                     nodes_[k].node.name + ">");
            fail(n.sourceFile, n.sourceLine, "Node without parent: <" + n.name + "> (not connected to root <" +
                                                 rootName_ + ">)");
        }
    }

    auto model = std::shared_ptr<RobotModel>(new RobotModel());
    model->type_ = type_;
    model->name_ = name_.empty() ? type_ : name_;
    model->filename_ = filename_;
    std::vector<NodeIndex> indexOfEntry(nodes_.size(), kNoIndex);
    for (std::size_t k = 0; k < order.size(); ++k)
        indexOfEntry[order[k]] = static_cast<NodeIndex>(k);
    model->nodes_.reserve(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        const std::size_t e = order[k];
        Node n = nodes_[e].node;
        n.parent = parentOf[e] == kNone ? kNoIndex : indexOfEntry[parentOf[e]];
        n.children.clear();
        for (std::size_t c : childrenOf[e])
            n.children.push_back(indexOfEntry[c]);
        n.jointIndex = kNoIndex;
        n.velocityIndex = kNoIndex;
        if (n.joint.isMovable())
        {
            n.jointIndex = static_cast<JointIndex>(model->nq_);
            n.velocityIndex = static_cast<JointIndex>(model->nv_);
            model->nq_ += n.joint.nq();
            model->nv_ += n.joint.nv();
            model->jointNodes_.push_back(static_cast<NodeIndex>(k));
        }
        model->nodeByName_.emplace(n.name, static_cast<NodeIndex>(k));
        model->nodes_.push_back(std::move(n));
    }
    // Subtree ranges, from the leaves up (children come after parents in preorder).
    for (std::size_t k = model->nodes_.size(); k-- > 0;)
    {
        Node& n = model->nodes_[k];
        n.subtreeEnd = static_cast<NodeIndex>(k + 1);
        for (NodeIndex c : n.children)
            n.subtreeEnd = std::max(n.subtreeEnd, model->nodes_[static_cast<std::size_t>(c)].subtreeEnd);
    }
    for (Node& n : model->nodes_)
        for (JointPropagation& p : n.joint.propagations)
        {
            model->hasPropagations_ = true;
            p.target = model->findNode(p.targetName);
            if (p.target == kNoIndex)
                fail(n.sourceFile, n.sourceLine,
                     "RobotNode <" + n.name + ">: PropagateJointValue names unknown node <" + p.targetName + ">");
            // A propagation copies one scalar value: a multi-DoF joint has no such value.
            if (isMultiDof(n.joint.type) || isMultiDof(model->node(p.target).joint.type))
                fail(n.sourceFile, n.sourceLine,
                     "RobotNode <" + n.name + ">: PropagateJointValue between <" + n.name + "> and <" +
                         p.targetName + ">: a " +
                         toString(isMultiDof(n.joint.type) ? n.joint.type : model->node(p.target).joint.type) +
                         " joint has several values and cannot propagate (expected revolute or prismatic joints)");
        }

    auto resolve = [&](const std::string& name, const std::string& file, int line, const std::string& what) {
        const NodeIndex i = model->findNode(name);
        if (i == kNoIndex)
            fail(file, line, what + " names node <" + name + ">, which is not present in the current robot");
        return i;
    };

    for (const NodeSetEntry& s : nodeSets_)
    {
        if (model->findNodeSet(s.name))
            fail(s.sourceFile, s.sourceLine, "RobotNodeSet <" + s.name + "> is defined twice");
        NodeSetSpec spec;
        spec.name = s.name;
        for (const std::string& n : s.nodeNames)
            spec.nodes.push_back(resolve(n, s.sourceFile, s.sourceLine, "RobotNodeSet <" + s.name + ">"));
        spec.kinematicRoot = 0;
        if (!s.kinematicRoot.empty())
        {
            const NodeIndex kr = model->findNode(s.kinematicRoot);
            if (kr == kNoIndex)
                warnAt(s.sourceFile, s.sourceLine,
                       "RobotNodeSet <" + s.name + ">: kinematicRoot <" + s.kinematicRoot +
                           "> not found, using the robot's root");
            else if (!std::all_of(spec.nodes.begin(), spec.nodes.end(),
                                  [&](NodeIndex n) { return model->isAncestorOrSelf(kr, n); }))
                warnAt(s.sourceFile, s.sourceLine,
                       "RobotNodeSet <" + s.name + ">: kinematicRoot <" + s.kinematicRoot +
                           "> is not an ancestor of all nodes, using the robot's root");
            else
                spec.kinematicRoot = kr;
        }
        if (!s.tcp.empty())
            spec.tcp = resolve(s.tcp, s.sourceFile, s.sourceLine, "RobotNodeSet <" + s.name + "> (attribute tcp)");
        else if (!spec.nodes.empty())
            spec.tcp = spec.nodes.back();
        for (const ConfigurationSpec& c : s.configurations)
            for (const auto& [node, value] : c.values)
            {
                (void)value;
                resolve(node, s.sourceFile, s.sourceLine, "Configuration <" + c.name + "> of RobotNodeSet <" + s.name + ">");
            }
        spec.configurations = s.configurations;
        model->nodeSets_.push_back(std::move(spec));
    }

    for (const EndEffectorEntry& e : endEffectors_)
    {
        if (model->findEndEffector(e.name))
            fail(e.sourceFile, e.sourceLine, "Endeffector <" + e.name + "> is defined twice");
        EndEffectorSpec spec;
        spec.name = e.name;
        if (e.base.empty())
            fail(e.sourceFile, e.sourceLine, "Endeffector <" + e.name + "> needs attribute 'base'");
        spec.base = resolve(e.base, e.sourceFile, e.sourceLine, "Endeffector <" + e.name + "> (attribute base)");
        spec.tcp = e.tcp.empty() ? spec.base
                                 : resolve(e.tcp, e.sourceFile, e.sourceLine,
                                           "Endeffector <" + e.name + "> (attribute tcp)");
        spec.gcp = e.gcp.empty() ? spec.tcp
                                 : resolve(e.gcp, e.sourceFile, e.sourceLine,
                                           "Endeffector <" + e.name + "> (attribute gcp)");
        for (const std::string& s : e.statics)
            spec.statics.push_back(resolve(s, e.sourceFile, e.sourceLine, "Endeffector <" + e.name + "> <Static>"));
        for (const EndEffectorEntry::Actor& a : e.actors)
        {
            ActorSpec actor;
            actor.name = a.name;
            for (const EndEffectorEntry::ActorNode& n : a.nodes)
                actor.nodes.push_back(
                    {resolve(n.name, e.sourceFile, e.sourceLine, "Endeffector <" + e.name + "> <Actor " + a.name + ">"),
                     n.direction, n.considerCollisions});
            spec.actors.push_back(std::move(actor));
        }
        spec.preshapes = e.preshapes;
        model->endEffectors_.push_back(std::move(spec));
    }

    for (const SensorEntry& s : sensors_)
    {
        SensorSpec spec = s.sensor;
        spec.node = resolve(s.nodeName, sourceFile_, sourceLine_, "Sensor <" + s.sensor.name + ">");
        model->sensors_.push_back(std::move(spec));
    }
    return model;
}

std::shared_ptr<const RobotModel> withNodeSet(const RobotModel& model, NodeSetSpec set)
{
    SIMOX_THROW_IF(model.findNodeSet(set.name), "RobotNodeSet <" + set.name + "> is defined twice");
    for (NodeIndex n : set.nodes)
        SIMOX_THROW_IF(n < 0 || static_cast<std::size_t>(n) >= model.numberOfNodes(),
                              "RobotNodeSet <" + set.name + ">: node index out of range");
    auto copy = std::make_shared<RobotModel>(model);
    copy->nodeSets_.push_back(std::move(set));
    return copy;
}

} // namespace simox::model
