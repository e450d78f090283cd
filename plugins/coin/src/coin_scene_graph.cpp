#include <simox/plugins/coin/coin_scene_graph.hpp>

#include <Inventor/SbColor.h>
#include <Inventor/SbRotation.h>
#include <Inventor/SbVec3f.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoNormal.h>
#include <Inventor/nodes/SoNormalBinding.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTransform.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace simox::coin
{

namespace
{

using simox::geometry::Color;
using simox::geometry::Material;
using simox::geometry::TriMesh;
namespace viz = simox::visualization;

SbVec3f toSbVec(const Eigen::Vector3d& v)
{
    return SbVec3f(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

SbRotation toSbRotation(const Eigen::Matrix3d& rotation)
{
    const Eigen::Quaterniond q(rotation);
    return SbRotation(static_cast<float>(q.x()), static_cast<float>(q.y()),
                      static_cast<float>(q.z()), static_cast<float>(q.w()));
}

SbColor rgb(const Color& c)
{
    return SbColor(c.r, c.g, c.b);
}

void setPose(SoTransform& transform, const Eigen::Isometry3d& pose)
{
    transform.translation.setValue(toSbVec(pose.translation()));
    transform.rotation.setValue(toSbRotation(pose.linear()));
}

SoTransform* transformFor(const Eigen::Isometry3d& pose)
{
    auto* transform = new SoTransform;
    setPose(*transform, pose);
    return transform;
}

/// Child 0 of an item separator made here: SoTransform (meshes, frames) or SoTranslation (points).
template <class Node> Node* firstChildAs(SoNode* item)
{
    auto* group = dynamic_cast<SoSeparator*>(item);
    if (group == nullptr || group->getNumChildren() == 0)
        return nullptr;
    return dynamic_cast<Node*>(group->getChild(0));
}

/// Coin's shininess is in [0, 1]; files written for OpenGL's exponent (up to 128) are mapped.
float coinShininess(float shininess)
{
    return std::clamp(shininess > 1.0f ? shininess / 128.0f : shininess, 0.0f, 1.0f);
}

float transparencyOf(const Material& m)
{
    return std::clamp(m.transparency > 0.0f ? m.transparency : 1.0f - m.diffuse.a, 0.0f, 1.0f);
}

void setMaterial(SoMaterial& node, int index, const Material& m)
{
    node.diffuseColor.set1Value(index, rgb(m.diffuse));
    node.ambientColor.set1Value(index, rgb(m.ambient));
    node.specularColor.set1Value(index, rgb(m.specular));
    node.emissiveColor.set1Value(index, SbColor(0.0f, 0.0f, 0.0f));
    node.shininess.set1Value(index, coinShininess(m.shininess));
    node.transparency.set1Value(index, transparencyOf(m));
}

SoMaterial* plainMaterial(const Color& color)
{
    Material m;
    m.diffuse = color;
    m.ambient = {color.r * 0.25f, color.g * 0.25f, color.b * 0.25f, 1.0f};
    m.transparency = 1.0f - std::clamp(color.a, 0.0f, 1.0f);
    auto* node = new SoMaterial;
    setMaterial(*node, 0, m);
    return node;
}

/// triangleMaterial is usable for per-face binding only when it names a material per triangle.
bool hasPerTriangleMaterials(const TriMesh& mesh)
{
    if (mesh.materials.size() < 2 || mesh.triangleMaterial.size() != mesh.triangles.size())
        return false;
    return std::all_of(mesh.triangleMaterial.begin(), mesh.triangleMaterial.end(),
                       [&](std::uint32_t i) { return i < mesh.materials.size(); });
}

/// What all items showing one TriMesh share.
struct MeshNodes
{
    SoSeparator* geometry = nullptr;
    SoMaterial* materials = nullptr;
    bool perFace = false;
};

MeshNodes buildMesh(const TriMesh& mesh)
{
    MeshNodes nodes;
    nodes.geometry = new SoSeparator;
    auto* hints = new SoShapeHints;
    // Meshes need not be closed or consistently oriented: no culling, lit from both sides.
    hints->vertexOrdering = SoShapeHints::COUNTERCLOCKWISE;
    hints->shapeType = SoShapeHints::UNKNOWN_SHAPE_TYPE;
    hints->creaseAngle = 0.5f;
    nodes.geometry->addChild(hints);

    auto* coordinates = new SoCoordinate3;
    coordinates->point.setNum(static_cast<int>(mesh.vertices.size()));
    SbVec3f* points = coordinates->point.startEditing();
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        points[i].setValue(mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z());
    coordinates->point.finishEditing();
    nodes.geometry->addChild(coordinates);

    if (mesh.normals.size() == mesh.triangles.size() && !mesh.triangles.empty())
    {
        auto* normals = new SoNormal;
        normals->vector.setNum(static_cast<int>(mesh.normals.size()));
        SbVec3f* n = normals->vector.startEditing();
        for (std::size_t i = 0; i < mesh.normals.size(); ++i)
            n[i].setValue(mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z());
        normals->vector.finishEditing();
        auto* binding = new SoNormalBinding;
        binding->value = SoNormalBinding::PER_FACE;
        nodes.geometry->addChild(normals);
        nodes.geometry->addChild(binding);
    }

    auto* faces = new SoIndexedFaceSet;
    faces->coordIndex.setNum(static_cast<int>(mesh.triangles.size() * 4));
    int32_t* index = faces->coordIndex.startEditing();
    for (const TriMesh::Triangle& t : mesh.triangles)
    {
        *index++ = static_cast<int32_t>(t[0]);
        *index++ = static_cast<int32_t>(t[1]);
        *index++ = static_cast<int32_t>(t[2]);
        *index++ = SO_END_FACE_INDEX;
    }
    faces->coordIndex.finishEditing();

    nodes.materials = new SoMaterial;
    nodes.perFace = hasPerTriangleMaterials(mesh);
    if (nodes.perFace)
    {
        for (std::size_t i = 0; i < mesh.materials.size(); ++i)
            setMaterial(*nodes.materials, static_cast<int>(i), mesh.materials[i]);
        faces->materialIndex.setNum(static_cast<int>(mesh.triangleMaterial.size()));
        int32_t* material = faces->materialIndex.startEditing();
        for (std::uint32_t m : mesh.triangleMaterial)
            *material++ = static_cast<int32_t>(m);
        faces->materialIndex.finishEditing();
    }
    else
    {
        setMaterial(*nodes.materials, 0,
                    mesh.materials.empty() ? Material{} : mesh.materials.front());
    }
    nodes.geometry->addChild(faces);
    return nodes;
}

SoSeparator* meshItem(const viz::MeshItem& item, const MeshNodes& shared)
{
    auto* separator = new SoSeparator;
    separator->addChild(transformFor(item.pose));
    auto* binding = new SoMaterialBinding;
    if (item.color)
    {
        separator->addChild(plainMaterial(*item.color));
        binding->value = SoMaterialBinding::OVERALL;
    }
    else
    {
        separator->addChild(shared.materials);
        binding->value =
            shared.perFace ? SoMaterialBinding::PER_FACE_INDEXED : SoMaterialBinding::OVERALL;
    }
    separator->addChild(binding);
    if (item.style == viz::MeshStyle::Wireframe)
    {
        auto* style = new SoDrawStyle;
        style->style = SoDrawStyle::LINES;
        style->lineWidth = 1.0f;
        auto* unlit = new SoLightModel;
        unlit->model = SoLightModel::BASE_COLOR;
        separator->addChild(style);
        separator->addChild(unlit);
    }
    separator->addChild(shared.geometry);
    return separator;
}

SoSeparator* frameItem(const viz::FrameItem& frame)
{
    auto* separator = new SoSeparator;
    separator->addChild(transformFor(frame.pose));
    auto* unlit = new SoLightModel;
    unlit->model = SoLightModel::BASE_COLOR;
    separator->addChild(unlit);
    auto* style = new SoDrawStyle;
    style->lineWidth = 2.0f;
    separator->addChild(style);

    auto* colours = new SoMaterial;
    colours->diffuseColor.set1Value(0, SbColor(1.0f, 0.0f, 0.0f));
    colours->diffuseColor.set1Value(1, SbColor(0.0f, 0.8f, 0.0f));
    colours->diffuseColor.set1Value(2, SbColor(0.0f, 0.0f, 1.0f));
    auto* binding = new SoMaterialBinding;
    binding->value = SoMaterialBinding::PER_PART;
    separator->addChild(colours);
    separator->addChild(binding);

    const auto length = static_cast<float>(frame.length);
    auto* coordinates = new SoCoordinate3;
    const SbVec3f axes[6] = {SbVec3f(0, 0, 0),      SbVec3f(length, 0, 0), SbVec3f(0, 0, 0),
                             SbVec3f(0, length, 0), SbVec3f(0, 0, 0),      SbVec3f(0, 0, length)};
    coordinates->point.setValues(0, 6, axes);
    separator->addChild(coordinates);
    auto* lines = new SoLineSet;
    const int32_t counts[3] = {2, 2, 2};
    lines->numVertices.setValues(0, 3, counts);
    separator->addChild(lines);

    if (!frame.label.empty())
    {
        auto* labelColour = new SoMaterial;
        labelColour->diffuseColor.setValue(0.1f, 0.1f, 0.1f);
        auto* overall = new SoMaterialBinding;
        overall->value = SoMaterialBinding::OVERALL;
        auto* font = new SoFont;
        font->size = 12.0f; // pixels: SoText2 is screen-aligned bitmap text
        auto* text = new SoText2;
        text->string.setValue(frame.label.c_str());
        separator->addChild(labelColour);
        separator->addChild(overall);
        separator->addChild(font);
        separator->addChild(text);
    }
    return separator;
}

SoSeparator* pointItem(const viz::PointItem& point)
{
    auto* separator = new SoSeparator;
    auto* translation = new SoTranslation;
    translation->translation.setValue(toSbVec(point.position));
    separator->addChild(translation);
    separator->addChild(plainMaterial(point.color));
    auto* sphere = new SoSphere;
    sphere->radius = static_cast<float>(point.radius);
    separator->addChild(sphere);
    return separator;
}

SoSeparator* lineItem(const viz::LineItem& line)
{
    auto* separator = new SoSeparator;
    auto* unlit = new SoLightModel;
    unlit->model = SoLightModel::BASE_COLOR;
    separator->addChild(unlit);
    auto* style = new SoDrawStyle;
    style->lineWidth = static_cast<float>(line.width);
    separator->addChild(style);
    separator->addChild(plainMaterial(line.color));

    const std::size_t used = line.strip ? line.points.size() : line.points.size() / 2 * 2;
    auto* coordinates = new SoCoordinate3;
    coordinates->point.setNum(static_cast<int>(used));
    SbVec3f* points = coordinates->point.startEditing();
    for (std::size_t i = 0; i < used; ++i)
        points[i] = toSbVec(line.points[i]);
    coordinates->point.finishEditing();
    separator->addChild(coordinates);

    auto* lines = new SoLineSet;
    if (line.strip)
    {
        if (used >= 2)
            lines->numVertices.setValue(static_cast<int32_t>(used));
        else
            lines->numVertices.setNum(0); // a single point is no line
    }
    else
    {
        lines->numVertices.setNum(static_cast<int>(used / 2));
        int32_t* counts = lines->numVertices.startEditing();
        for (std::size_t i = 0; i < used / 2; ++i)
            counts[i] = 2;
        lines->numVertices.finishEditing();
    }
    separator->addChild(lines);
    return separator;
}

} // namespace

SoSeparator* toSceneGraph(const viz::DrawList& content)
{
    auto* root = new SoSeparator;
    root->ref(); // nothing below may delete it while children are added
    std::unordered_map<const TriMesh*, MeshNodes> shared;
    for (const viz::MeshItem& item : content.meshes)
    {
        if (!item.mesh || item.mesh->empty())
        {
            root->addChild(new SoSeparator); // keeps one child per item
            continue;
        }
        auto found = shared.find(item.mesh.get());
        if (found == shared.end())
        {
            found = shared.emplace(item.mesh.get(), buildMesh(*item.mesh)).first;
            // Held while the graph is built; released below, which deletes the nodes no item
            // took (a mesh's materials when every item that shows it has its own colour).
            found->second.geometry->ref();
            found->second.materials->ref();
        }
        root->addChild(meshItem(item, found->second));
    }
    for (const viz::FrameItem& frame : content.frames)
        root->addChild(frameItem(frame));
    for (const viz::PointItem& point : content.points)
        root->addChild(pointItem(point));
    for (const viz::LineItem& line : content.lines)
        root->addChild(lineItem(line));
    for (auto& entry : shared)
    {
        entry.second.geometry->unref();
        entry.second.materials->unref();
    }
    root->unrefNoDelete(); // the caller owns it, refcount 0 as Coin hands out new nodes
    return root;
}

bool updateTransforms(SoSeparator& graph, const viz::DrawList& content)
{
    const std::size_t items = content.meshes.size() + content.frames.size() +
                              content.points.size() + content.lines.size();
    if (static_cast<std::size_t>(graph.getNumChildren()) != items)
        return false;
    int child = 0;
    for (const viz::MeshItem& item : content.meshes)
    {
        // Empty meshes are empty separators: nothing to move.
        if (auto* transform = firstChildAs<SoTransform>(graph.getChild(child)))
            setPose(*transform, item.pose);
        ++child;
    }
    for (const viz::FrameItem& frame : content.frames)
    {
        if (auto* transform = firstChildAs<SoTransform>(graph.getChild(child)))
            setPose(*transform, frame.pose);
        ++child;
    }
    for (const viz::PointItem& point : content.points)
    {
        if (auto* translation = firstChildAs<SoTranslation>(graph.getChild(child)))
            translation->translation.setValue(toSbVec(point.position));
        ++child;
    }
    for (const viz::LineItem& line : content.lines)
        graph.replaceChild(child++, lineItem(line));
    return true;
}

void applyCamera(SoPerspectiveCamera& target, const viz::Camera& camera, int width, int height)
{
    // Coin's camera axes in ours: x the same, y and z reversed (a half turn about x).
    Eigen::Matrix3d coinAxes = camera.pose.linear();
    coinAxes.col(1) = -coinAxes.col(1);
    coinAxes.col(2) = -coinAxes.col(2);
    target.position.setValue(toSbVec(camera.eye()));
    target.orientation.setValue(toSbRotation(coinAxes));
    target.heightAngle = static_cast<float>(camera.verticalFieldOfViewDegrees * M_PI / 180.0);
    target.nearDistance = static_cast<float>(camera.nearPlane);
    target.farDistance = static_cast<float>(camera.farPlane);
    target.aspectRatio = height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f;
    target.viewportMapping = SoCamera::LEAVE_ALONE;
    target.focalDistance = static_cast<float>(std::max(camera.nearPlane, 1.0));
}

SoPerspectiveCamera* makeCamera(const viz::Camera& camera, int width, int height)
{
    auto* node = new SoPerspectiveCamera;
    applyCamera(*node, camera, width, height);
    return node;
}

SoDirectionalLight* makeHeadlight(const viz::Camera& camera)
{
    auto* light = new SoDirectionalLight;
    light->direction.setValue(toSbVec(camera.viewDirection()));
    light->intensity = kHeadlightIntensity;
    light->color.setValue(1.0f, 1.0f, 1.0f);
    return light;
}

} // namespace simox::coin
