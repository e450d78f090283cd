#include <simox/io/object_reader.hpp>

#include "object_element_reader.hpp"

#include <simox/core/input_file.hpp>
#include <simox/core/exception.hpp>
#include <simox/geometry/mass_properties.hpp>

#include <algorithm>
#include <filesystem>

namespace simox::io
{
namespace fs = std::filesystem;

const char* rootTagOf(ObjectKind kind)
{
    return kind == ObjectKind::Obstacle ? "Obstacle" : "ManipulationObject";
}

namespace detail
{

const Element& exactRoot(const simox::xml::Document& document, const std::string& tag)
{
    const auto& topLevel = document.documentNode().children();
    for (const auto& e : topLevel)
        if (e->name() == tag)
            return *e;
    // Simox looks the root up case-sensitively; say what was there so a wrong case is obvious.
    if (topLevel.empty())
        throw simox::Exception(document.file(), 1,
                                    "No <" + tag + "> tag in XML definition (empty document)");
    const Element& found = *topLevel.front();
    fail(found, "No <" + tag + "> tag in XML definition: the root element is <" + found.name() +
                    "> (the root tag <" + tag + "> is case-sensitive)");
}

GraspSpec parseGrasp(const Element& e, const std::string& graspSetName,
                     const simox::WarningSink& warnings)
{
    GraspSpec grasp;
    grasp.name = attributeOr(e, "name", "");
    grasp.quality = numberOr(e, "quality", 0.0);
    grasp.creation = attributeOr(e, "creation", "");
    grasp.preshape = attributeOr(e, "preshape", "");
    const std::string where =
        "<Grasp name='" + grasp.name + "'> of GraspSet <" + graspSetName + ">";
    bool haveTransform = false;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("transform"))
        {
            if (haveTransform)
                fail(c, where + " has two <Transform> tags");
            haveTransform = true;
            grasp.objectInTcp = parseTransform(c, warnings);
        }
        else if (c.is("configuration"))
        {
            if (grasp.configuration)
                fail(c, where + " has a second <Configuration> (at most one is allowed)");
            grasp.configuration = parseConfiguration(c, false);
        }
        else
            fail(c, "XML definition <" + c.name() + "> not supported in " + where +
                        " (expected <Transform> or <Configuration>)");
    }
    if (!haveTransform)
        warn(warnings, e,
             where + " has no <Transform>: the object pose in the TCP frame is the identity");
    return grasp;
}

GraspSetSpec parseGraspSet(const Element& e, const std::string& objectName,
                           const simox::WarningSink& warnings)
{
    GraspSetSpec set;
    auto requireNonEmpty = [&](const char* attribute)
    {
        const Attribute* a = e.attribute(attribute);
        if (!a || a->value.empty())
            fail(e, "<GraspSet> of ManipulationObject <" + objectName +
                        "> needs a non-empty attribute '" + attribute + "'");
        return a->value;
    };
    set.name = requireNonEmpty("name");
    set.robotType = requireNonEmpty("RobotType");
    set.endEffector = requireNonEmpty("EndEffector");
    for (const auto& cp : e.children())
    {
        if (!cp->is("grasp"))
            fail(*cp, "XML definition <" + cp->name() + "> not supported in <GraspSet name='" +
                          set.name + "'> (expected <Grasp>)");
        GraspSpec grasp = parseGrasp(*cp, set.name, warnings);
        if (grasp.name.empty())
        {
            // Grasps are looked up by name, so a nameless one gets a unique name.
            grasp.name = "Grasp " + std::to_string(set.grasps.size());
            warn(warnings, *cp,
                 "<Grasp> without a name in GraspSet <" + set.name + ">: calling it '" +
                     grasp.name + "'");
        }
        if (std::any_of(set.grasps.begin(), set.grasps.end(),
                        [&](const GraspSpec& g) { return g.name == grasp.name; }))
            fail(*cp, "GraspSet <" + set.name + "> has two grasps named '" + grasp.name + "'");
        set.grasps.push_back(std::move(grasp));
    }
    return set;
}

ObjectReader::ObjectReader(const LoadOptions& options, MeshCache* cache)
    : options_(options), cache_(cache)
{
}

ObjectSpec ObjectReader::readDocument(const simox::xml::Document& document, ObjectKind kind,
                                      const PathContext& context, const std::string& filename)
{
    ObjectSpec object = readElement(exactRoot(document, rootTagOf(kind)), kind, context);
    if (object.filename.empty())
        object.filename = filename;
    return object;
}

ObjectSpec ObjectReader::readElement(const Element& e, ObjectKind kind, const PathContext& context)
{
    const std::string tag = rootTagOf(kind);
    checkAllowedAttributes(e, {"name"});
    const std::string name = attributeOr(e, "name", "");

    if (const Element* file = e.firstChild("file"))
    {
        // Only <GlobalPose> (and the name) apply on top of an included object file.
        ObjectSpec object = readIncluded(*file, kind, context);
        if (!name.empty())
            object.name = name;
        object.sourceFile = e.file();
        object.sourceLine = e.line();
        for (const auto& cp : e.children())
        {
            if (cp->is("globalpose"))
                object.globalPose = parseWrappedTransform(*cp, options_.warnings);
            else if (cp.get() != file)
                warn(options_.warnings, *cp,
                     "<" + cp->name() + "> in <" + e.name() + " name='" + object.name +
                         "'> is ignored: the object comes from its <File>");
        }
        return object;
    }

    if (name.empty())
        fail(e, tag + " definition expects attribute 'name'");
    ObjectSpec object;
    object.kind = kind;
    object.name = name;
    object.sourceFile = e.file();
    object.sourceLine = e.line();
    const std::string where = tag + " <" + name + ">";
    bool haveVisualization = false, haveCollision = false, havePhysics = false, havePose = false;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("visualization"))
        {
            if (haveVisualization)
                fail(c, where + " has two <Visualization> tags");
            haveVisualization = true;
            object.visualization = parseGeometryTag(c, context, true, options_.warnings).spec;
            if (object.visualization.useAsCollisionModel && haveCollision)
                fail(c,
                     where +
                         ": Two collision tags defined (<CollisionModel> and UseAsCollisionModel)");
        }
        else if (c.is("collisionmodel"))
        {
            if (haveCollision)
                fail(c, where + " has two <CollisionModel> tags");
            if (object.visualization.useAsCollisionModel)
                fail(c,
                     where +
                         ": Two collision tags defined (UseAsCollisionModel and <CollisionModel>)");
            haveCollision = true;
            object.collision = parseGeometryTag(c, context, false, options_.warnings).spec;
        }
        else if (c.is("physics"))
        {
            if (havePhysics)
                fail(c, where + " has two <Physics> tags");
            havePhysics = true;
            object.physics = parsePhysics(c, options_.warnings);
        }
        else if (c.is("globalpose"))
        {
            if (havePose)
                fail(c, where + " has two <GlobalPose> tags");
            havePose = true;
            object.globalPose = parseWrappedTransform(c, options_.warnings);
        }
        else if (c.is("graspset") && kind == ObjectKind::ManipulationObject)
        {
            GraspSetSpec set = parseGraspSet(c, name, options_.warnings);
            if (std::any_of(object.graspSets.begin(), object.graspSets.end(),
                            [&](const GraspSetSpec& g) { return g.name == set.name; }))
                fail(c, where + " has two grasp sets named '" + set.name + "'");
            object.graspSets.push_back(std::move(set));
        }
        else
            fail(c, "XML definition <" + c.name() + "> not supported in " + where +
                        (kind == ObjectKind::ManipulationObject
                             ? " (expected Visualization, CollisionModel, Physics, GlobalPose, "
                               "GraspSet or File)"
                             : " (expected Visualization, CollisionModel, Physics, GlobalPose or "
                               "File)"));
    }
    return object;
}

ObjectSpec ObjectReader::readIncluded(const Element& fileElement, ObjectKind kind,
                                      const PathContext& context)
{
    const std::string path = resolveFileElement(fileElement, context, options_.warnings);
    std::error_code ec;
    if (const std::string why = simox::whyNotARegularFile(path); !why.empty())
        fail(fileElement, "cannot open included " + std::string(rootTagOf(kind)) + " file '" +
                              fileElement.text() + "' (" +
                              (why == "no such file" ? "not found as given, below '" + context.basePath +
                                                           "' or below a data path"
                                                     : path + " " + why) +
                              ")");
    const std::string canonical = fs::weakly_canonical(path, ec).string();
    if (std::find(includeStack_.begin(), includeStack_.end(), canonical) != includeStack_.end())
        fail(fileElement, "recursive include of object file '" + path + "'");
    includeStack_.push_back(canonical);
    struct PopOnExit
    {
        std::vector<std::string>& stack;
        ~PopOnExit() { stack.pop_back(); }
    } pop{includeStack_};
    const simox::xml::Document document = simox::xml::Document::parseFile(path);
    return readDocument(document, kind, context.in(fs::path(path).parent_path().string()), path);
}

void ObjectReader::loadMeshes(ObjectSpec& object)
{
    const simox::geometry::MeshLoaderSet& loaders = meshLoadersOr(options_.meshLoaders);
    auto onError = [&](const std::string& message)
    {
        const std::string text =
            std::string(rootTagOf(object.kind)) + " <" + object.name + ">: " + message;
        if (options_.strict)
            throw simox::Exception(object.sourceFile, object.sourceLine, text);
        if (options_.warnings)
            options_.warnings(simox::Warning{object.sourceFile, object.sourceLine, text});
    };
    loadGeometrySpec(object.visualization, loaders, cache_, onError, options_.warnings);
    if (object.visualization.useAsCollisionModel)
        object.collision = object.visualization; // the visual itself is the collision model
    else
        loadGeometrySpec(object.collision, loaders, cache_, onError, options_.warnings);

    // Physics defaults that need the mesh (spec 3.10), as for robot nodes.
    const simox::geometry::TriMesh* mesh = object.collision.hasMesh() ? object.collision.mesh.get()
                                           : object.visualization.hasMesh()
                                               ? object.visualization.mesh.get()
                                               : nullptr;
    simox::model::Physics& p = object.physics;
    if (p.comLocation == simox::model::Physics::CoMLocation::VisualizationBBoxCenter)
        p.localCoM = mesh
                         ? Eigen::Vector3d(simox::geometry::boundingBoxCenter(*mesh).cast<double>())
                         : Eigen::Vector3d::Zero();
    if (!p.inertiaGiven)
        p.inertia =
            simox::geometry::defaultInertia(static_cast<float>(p.massKg), mesh).cast<double>();
}

} // namespace detail

namespace
{
ObjectSpec readObject(const simox::xml::Document& document, const std::string& basePath,
                      const std::string& filename, ObjectKind kind, const LoadOptions& options)
{
    LoadOptions o = options;
    if (!o.warnings)
        o.warnings = simox::stderrWarningSink();
    detail::MeshCache meshes;
    detail::ObjectReader reader(o, &meshes);
    ObjectSpec object =
        reader.readDocument(document, kind, detail::PathContext{basePath, &o.dataPaths}, filename);
    reader.loadMeshes(object);
    return object;
}
} // namespace

ObjectSpec loadObject(const std::filesystem::path& file, ObjectKind kind, const LoadOptions& options)
{
    const std::optional<fs::path> resolved = findDataFile(file.string(), options.dataPaths);
    if (!resolved)
        throw simox::Exception(file.string(), 0,
                               std::string("cannot open ") + rootTagOf(kind) +
                                   " file: " + dataFileNotFoundReason(file.string()));
    const simox::xml::Document document = simox::xml::Document::parseFile(resolved->string());
    return readObject(document, resolved->parent_path().string(), resolved->string(), kind, options);
}

ObjectSpec loadObjectFromString(const std::string& xml, const std::filesystem::path& basePath,
                                ObjectKind kind, const LoadOptions& options)
{
    const simox::xml::Document document = simox::xml::Document::parse(xml, "<string>");
    return readObject(document, basePath.string(), "", kind, options);
}

} // namespace simox::io
