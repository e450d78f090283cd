#include <simox/io/scene_reader.hpp>

#include "object_element_reader.hpp"

#include <simox/core/input_file.hpp>
#include <simox/core/exception.hpp>
#include <simox/io/robot_reader.hpp>

#include <algorithm>
#include <filesystem>

namespace simox::io
{
namespace fs = std::filesystem;
using simox::model::NodeIndex;
using simox::model::NodeSetSpec;
using simox::model::RobotModel;

namespace
{
using namespace detail;

/// Reads the scene's elements; the cross references are resolved once everything is read.
class SceneReader
{
  public:
    /// `options.warnings` must be set; `basePath` is where relative names resolve from.
    SceneReader(const LoadOptions& options, const std::string& basePath)
        : options_(options), context_{basePath, &options_.dataPaths}, objects_(options_, &meshes_)
    {
    }

    SceneSpec read(const simox::xml::Document& document)
    {
        const Element& root = exactRoot(document, "Scene");
        checkAllowedAttributes(root, {"name"});
        const Attribute* name = root.attribute("name");
        if (!name || name->value.empty())
            fail(root, "<Scene> needs a non-empty attribute 'name'");
        scene_.name = name->value;

        std::vector<const Element*> sets, trajectories;
        // Scenes look robots and objects up by name: a second one of a name would be unreachable.
        std::vector<std::pair<std::string, int>> robotNames, objectNames;
        auto unique = [](std::vector<std::pair<std::string, int>>& names, const Element& c,
                         const std::string& given, const char* what)
        {
            for (const auto& [known, line] : names)
                if (known == given)
                    fail(c, "<" + c.name() + " name='" + given + "'>: the scene already has " + what +
                                " of that name (line " + std::to_string(line) + ")");
            names.emplace_back(given, c.line());
        };
        for (const auto& cp : root.children())
        {
            const Element& c = *cp;
            if (c.is("robot"))
            {
                scene_.robots.push_back(readRobot(c));
                unique(robotNames, c, scene_.robots.back().name, "a robot");
            }
            else if (c.is("obstacle"))
            {
                scene_.obstacles.push_back(objects_.readElement(c, ObjectKind::Obstacle, context_));
                unique(objectNames, c, scene_.obstacles.back().name, "an obstacle or manipulation object");
            }
            else if (c.is("manipulationobject"))
            {
                scene_.manipulationObjects.push_back(
                    objects_.readElement(c, ObjectKind::ManipulationObject, context_));
                unique(objectNames, c, scene_.manipulationObjects.back().name,
                       "an obstacle or manipulation object");
            }
            else if (c.is("sceneobjectset"))
                sets.push_back(&c);
            else if (c.is("trajectory"))
                trajectories.push_back(&c);
            else
                fail(c, "XML node of type <" + c.name() + "> is not supported in <Scene name='" +
                            scene_.name +
                            "'> (expected Robot, Obstacle, ManipulationObject, SceneObjectSet or "
                            "Trajectory)");
        }
        // Sets may name objects defined after them, trajectories robots defined after them.
        for (const Element* s : sets)
            scene_.sceneObjectSets.push_back(readSceneObjectSet(*s));
        for (const Element* t : trajectories)
            scene_.trajectories.push_back(readTrajectory(*t));
        for (ObjectSpec& o : scene_.obstacles)
            objects_.loadMeshes(o);
        for (ObjectSpec& o : scene_.manipulationObjects)
            objects_.loadMeshes(o);
        return std::move(scene_);
    }

  private:
    SceneRobotSpec readRobot(const Element& e)
    {
        SceneRobotSpec robot;
        const Attribute* name = e.attribute("name");
        if (!name || name->value.empty())
            fail(e, "<Robot> in a scene needs a non-empty attribute 'name'");
        robot.name = name->value;
        const Attribute* initConfig = e.attribute("initConfig");
        if (initConfig)
            robot.initConfig = initConfig->value;
        for (const Attribute& a : e.attributes())
            if (!a.name.empty() && toLower(a.name) != "name" && toLower(a.name) != "initconfig")
                warn(options_.warnings, e,
                     "Ignoring unknown attribute '" + a.name + "' of scene <Robot name='" +
                         robot.name + "'>");

        const std::string where = "scene <Robot name='" + robot.name + "'>";
        const Element* file = nullptr;
        const Element* pose = nullptr;
        std::vector<const Element*> configurations, nodeSets;
        for (const auto& cp : e.children())
        {
            const Element& c = *cp;
            if (c.is("file"))
            {
                if (file)
                    fail(c, where + " has a second <File> (exactly one is allowed)");
                file = &c;
            }
            else if (c.is("configuration"))
                configurations.push_back(&c);
            else if (c.is("globalpose"))
            {
                if (pose)
                    fail(c, where + " has two <GlobalPose> tags");
                pose = &c;
            }
            else if (c.is("robotnodeset") || c.is("modelnodeset"))
                nodeSets.push_back(&c);
            else
                fail(c, "XML node of type <" + c.name() + "> is not supported in " + where +
                            " (expected File, Configuration, GlobalPose or RobotNodeSet)");
        }
        if (!file)
            fail(e, "Missing file definition in " + where + " (expected one <File>)");
        robot.model = loadRobotModel(*file, where);

        for (const Element* c : configurations)
            robot.configurations.push_back(
                checkedConfiguration(*c, *robot.model, robot.configurations, where));
        if (initConfig && std::none_of(robot.configurations.begin(), robot.configurations.end(),
                                       [&](const simox::model::ConfigurationSpec& c)
                                       { return c.name == robot.initConfig; }))
            fail(e, *initConfig,
                 where + ": initConfig '" + robot.initConfig +
                     "' names no <Configuration> of this robot");
        if (pose)
            robot.globalPose = parseWrappedTransform(*pose, options_.warnings);
        for (const Element* s : nodeSets)
        {
            NodeSetSpec set = readNodeSet(*s, *robot.model, where);
            robot.sceneNodeSets.push_back(set.name);
            robot.model = simox::model::withNodeSet(*robot.model, std::move(set));
        }
        return robot;
    }

    std::shared_ptr<const RobotModel> loadRobotModel(const Element& file, const std::string& where)
    {
        const std::string path = resolveFileElement(file, context_, options_.warnings);
        std::error_code ec;
        if (const std::string why = simox::whyNotARegularFile(path); !why.empty())
            fail(file, "Invalid robot file in " + where + ": '" + file.text() + "' " +
                           (why == "no such file" ? "not found (as given, below '" + context_.basePath +
                                                        "' or below a data path)"
                                                  : "(" + path + ") " + why));
        try
        {
            return io::loadRobotModel(path, options_);
        }
        catch (const simox::Exception& ex)
        {
            fail(file, "Invalid robot file '" + file.text() + "' in " + where + ": " + ex.what());
        }
    }

    simox::model::ConfigurationSpec
    checkedConfiguration(const Element& e, const RobotModel& model,
                         const std::vector<simox::model::ConfigurationSpec>& existing,
                         const std::string& where)
    {
        simox::model::ConfigurationSpec config = parseConfiguration(e, true);
        if (std::any_of(existing.begin(), existing.end(),
                        [&](const simox::model::ConfigurationSpec& c)
                        { return c.name == config.name; }))
            fail(e, where + " has two configurations named '" + config.name + "'");
        // Unknown nodes are dropped with a warning, as Simox does when it builds the RobotConfig.
        auto unknown = [&](const std::pair<std::string, double>& v)
        {
            if (model.findNode(v.first) != simox::model::kNoIndex)
                return false;
            warn(options_.warnings, e,
                 "<Configuration name='" + config.name + "'> of " + where + ": node <" + v.first +
                     "> is not in the robot, value dropped");
            return true;
        };
        config.values.erase(std::remove_if(config.values.begin(), config.values.end(), unknown),
                            config.values.end());
        if (!config.tcp.empty() && model.findNode(config.tcp) == simox::model::kNoIndex)
            fail(e, "<Configuration name='" + config.name + "'> of " + where + ": tcp <" +
                        config.tcp + "> is not a node of the robot");
        return config;
    }

    NodeSetSpec readNodeSet(const Element& e, const RobotModel& model, const std::string& where)
    {
        NodeSetTag tag = parseNodeSetTag(e);
        NodeSetSpec set;
        set.name = tag.name;
        const std::string& kinematicRoot = tag.kinematicRoot;
        const std::string& tcp = tag.tcp;
        if (set.name.empty())
        {
            set.name = model.type() + "_RobotNodeSet_" + std::to_string(unnamedSetCounter_++);
            warn(options_.warnings, e,
                 "<" + e.name() + "> without a name in " + where + ": calling it '" + set.name +
                     "'");
        }
        const std::string what = "<" + e.name() + " name='" + set.name + "'> of " + where;
        if (model.findNodeSet(set.name))
            fail(e, what + ": the robot already has a node set of that name");
        auto resolve = [&](const Element& at, const std::string& name, const std::string& role)
        {
            const NodeIndex i = model.findNode(name);
            if (i == simox::model::kNoIndex)
                fail(at,
                     what + ": " + role + " <" + name + "> is not present in the current robot");
            return i;
        };
        for (std::size_t k = 0; k < tag.nodes.size(); ++k)
            set.nodes.push_back(resolve(*tag.nodes[k], tag.nodeNames[k], "node"));
        set.kinematicRoot = model.root();
        if (!kinematicRoot.empty())
        {
            const NodeIndex kr = model.findNode(kinematicRoot);
            if (kr == simox::model::kNoIndex)
                warn(options_.warnings, e,
                     what + ": kinematicRoot <" + kinematicRoot +
                         "> not found, using the robot's root");
            else if (!std::all_of(set.nodes.begin(), set.nodes.end(),
                                  [&](NodeIndex n) { return model.isAncestorOrSelf(kr, n); }))
                warn(options_.warnings, e,
                     what + ": kinematicRoot <" + kinematicRoot +
                         "> is not an ancestor of all nodes, using the robot's root");
            else
                set.kinematicRoot = kr;
        }
        if (!tcp.empty())
            set.tcp = resolve(e, tcp, "tcp");
        else if (!set.nodes.empty())
            set.tcp = set.nodes.back();
        return set;
    }

    bool hasObject(const std::string& name) const
    {
        auto named = [&](const ObjectSpec& o) { return o.name == name; };
        return std::any_of(scene_.obstacles.begin(), scene_.obstacles.end(), named) ||
               std::any_of(scene_.manipulationObjects.begin(), scene_.manipulationObjects.end(),
                           named);
    }

    SceneObjectSetSpec readSceneObjectSet(const Element& e)
    {
        SceneObjectSetSpec set;
        const Attribute* name = e.attribute("name");
        if (!name || name->value.empty())
            fail(e, "<SceneObjectSet> needs a non-empty attribute 'name'");
        set.name = name->value;
        if (std::any_of(scene_.sceneObjectSets.begin(), scene_.sceneObjectSets.end(),
                        [&](const SceneObjectSetSpec& s) { return s.name == set.name; }))
            fail(e, "<SceneObjectSet name='" + set.name + "'> is defined twice");
        for (const auto& cp : e.children())
        {
            if (!cp->is("sceneobject"))
                fail(*cp, "XML node of type <" + cp->name() +
                              "> is not supported in <SceneObjectSet name='" + set.name +
                              "'> (expected <SceneObject name>)");
            const std::string member = requireAttribute(*cp, "name").value;
            if (!hasObject(member))
                fail(*cp, "<SceneObjectSet name='" + set.name + "'>: <SceneObject name='" + member +
                              "'> names no obstacle or manipulation object of the scene");
            set.members.push_back(member);
        }
        return set;
    }

    TrajectorySpec readTrajectory(const Element& e)
    {
        TrajectorySpec trajectory;
        trajectory.name = "Trajectory";
        const Attribute* robotType = nullptr;
        const Attribute* nodeSet = nullptr;
        const Attribute* dim = nullptr;
        std::vector<std::string> seen;
        for (const Attribute& a : e.attributes())
        {
            std::string key = toLower(a.name);
            if (key == "model")
                key = "robot";
            else if (key == "modelnodeset")
                key = "robotnodeset";
            else if (key == "dimension")
                key = "dim";
            if (std::find(seen.begin(), seen.end(), key) != seen.end())
                fail(e, a, "<Trajectory> has attribute '" + a.name + "' twice");
            seen.push_back(key);
            if (key == "name")
                trajectory.name = a.value;
            else if (key == "robot")
                robotType = &a;
            else if (key == "robotnodeset")
                nodeSet = &a;
            else if (key == "dim")
                dim = &a;
        }
        const std::string where = "<Trajectory name='" + trajectory.name + "'>";
        if (!robotType)
            fail(e, where + " needs attribute 'Robot' (the robot type)");
        if (!nodeSet)
            fail(e, where + " needs attribute 'RobotNodeSet'");
        const auto robot = std::find_if(scene_.robots.begin(), scene_.robots.end(),
                                        [&](const SceneRobotSpec& r)
                                        { return r.model->type() == robotType->value; });
        if (robot == scene_.robots.end())
            fail(e, *robotType,
                 where + ": no robot of type '" + robotType->value + "' in the scene");
        trajectory.robot = static_cast<std::size_t>(robot - scene_.robots.begin());
        trajectory.robotType = robotType->value;
        const NodeSetSpec* set = robot->model->findNodeSet(nodeSet->value);
        if (!set)
            fail(e, *nodeSet,
                 where + ": robot '" + robot->name + "' has no RobotNodeSet <" + nodeSet->value +
                     ">");
        trajectory.nodeSet = set->name;
        const std::size_t size = set->nodes.size();
        trajectory.dimension = size;
        if (dim)
        {
            const double written = parseNumber(e, *dim);
            if (written != static_cast<double>(size))
                warn(options_.warnings, e,
                     where + ": dim=" + dim->value + " differs from the size " +
                         std::to_string(size) + " of RobotNodeSet <" + set->name + ">; using " +
                         std::to_string(size));
        }
        for (const auto& pp : e.children())
        {
            const Element& p = *pp;
            if (!p.is("point"))
                fail(p, "XML node of type <" + p.name() + "> is not supported in " + where +
                            " (expected <Point>)");
            Eigen::VectorXd point(static_cast<Eigen::Index>(size));
            std::size_t count = 0;
            for (const auto& cp : p.children())
            {
                if (!cp->is("c"))
                    fail(*cp, "<" + cp->name() + "> is not supported in <Point> of " + where +
                                  " (expected <c value>)");
                if (count < size)
                    point[static_cast<Eigen::Index>(count)] = requireNumber(*cp, "value");
                ++count;
            }
            if (count != size)
                fail(p, "<Point> of " + where + " has " + std::to_string(count) +
                            " values, expected " + std::to_string(size) +
                            " (the size of RobotNodeSet <" + set->name + ">)");
            trajectory.points.push_back(std::move(point));
        }
        return trajectory;
    }

    LoadOptions options_;
    PathContext context_;
    MeshCache meshes_;
    ObjectReader objects_;
    SceneSpec scene_;
    int unnamedSetCounter_ = 0;
};

SceneSpec readScene(const simox::xml::Document& document, const std::string& basePath,
                    const LoadOptions& options)
{
    LoadOptions o = options;
    if (!o.warnings)
        o.warnings = simox::stderrWarningSink();
    SceneReader reader(o, basePath);
    return reader.read(document);
}
} // namespace

SceneSpec loadScene(const std::filesystem::path& file, const LoadOptions& options)
{
    const std::optional<fs::path> resolved = findDataFile(file.string(), options.dataPaths);
    if (!resolved)
        throw simox::Exception(file.string(), 0,
                               "cannot open scene file: " + dataFileNotFoundReason(file.string()));
    const simox::xml::Document document = simox::xml::Document::parseFile(resolved->string());
    return readScene(document, resolved->parent_path().string(), options);
}

SceneSpec loadSceneFromString(const std::string& xml, const std::filesystem::path& basePath,
                              const LoadOptions& options)
{
    const simox::xml::Document document = simox::xml::Document::parse(xml, "<string>");
    return readScene(document, basePath.string(), options);
}

} // namespace simox::io
