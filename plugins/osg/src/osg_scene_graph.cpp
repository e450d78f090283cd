#include <simox/plugins/osg/osg_scene_graph.hpp>

#include <osg/BlendFunc>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/PolygonMode>
#include <osg/Shape>
#include <osg/ShapeDrawable>
#include <osgText/Text>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace simox::osgviz
{
namespace
{

using geometry::Color;
using geometry::Material;
using geometry::TriMesh;

osg::Vec4 toVec4(const Color& c) { return {c.r, c.g, c.b, c.a}; }

/// An OSG matrix from an Eigen isometry: OSG stores the transpose of the mathematical matrix
/// (row vectors), which is exactly Eigen's column-major memory layout.
osg::Matrixd toMatrix(const Eigen::Isometry3d& pose)
{
    const Eigen::Matrix4d m = pose.matrix();
    return osg::Matrixd(m.data());
}

osg::ref_ptr<osg::Material> makeMaterial(const Material& source)
{
    osg::ref_ptr<osg::Material> material = new osg::Material;
    const float alpha = std::clamp(1.0f - source.transparency, 0.0f, 1.0f);
    Color diffuse = source.diffuse;
    diffuse.a *= alpha;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, toVec4(diffuse));
    material->setAmbient(osg::Material::FRONT_AND_BACK, toVec4(source.ambient));
    material->setSpecular(osg::Material::FRONT_AND_BACK, toVec4(source.specular));
    // Simox (like VRML / Open Inventor) gives shininess in [0, 1]; OpenGL's exponent is [0, 128].
    material->setShininess(osg::Material::FRONT_AND_BACK, std::clamp(source.shininess, 0.0f, 1.0f) * 128.0f);
    return material;
}

osg::ref_ptr<osg::Material> makeMaterial(const Color& color)
{
    Material source;
    source.diffuse = color;
    source.ambient = {0.4f * color.r, 0.4f * color.g, 0.4f * color.b, 1.0f};
    return makeMaterial(source);
}

/// Material (and blending when it is translucent) on `stateSet`.
void applyMaterial(osg::StateSet& stateSet, osg::ref_ptr<osg::Material> material, bool override)
{
    const unsigned int flags = osg::StateAttribute::ON | (override ? unsigned(osg::StateAttribute::OVERRIDE) : 0u);
    stateSet.setAttributeAndModes(material.get(), flags);
    if (material->getDiffuse(osg::Material::FRONT).a() < 0.999f)
    {
        stateSet.setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), flags);
        stateSet.setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
}

/// One geometry per material used by `mesh`; vertices are expanded per triangle so each triangle
/// keeps its own (flat) normal, as the mesh defines normals per triangle.
osg::ref_ptr<osg::Geode> buildMeshGeode(const TriMesh& mesh)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    const std::size_t materialCount = std::max<std::size_t>(mesh.materials.size(), 1);
    std::vector<std::vector<std::size_t>> trianglesOfMaterial(materialCount);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        std::size_t m = t < mesh.triangleMaterial.size() ? mesh.triangleMaterial[t] : 0;
        if (m >= materialCount)
            m = 0; // an out-of-range index is drawn with the first material rather than dropped
        trianglesOfMaterial[m].push_back(t);
    }
    const bool haveNormals = mesh.normals.size() == mesh.triangles.size();
    for (std::size_t m = 0; m < materialCount; ++m)
    {
        if (trianglesOfMaterial[m].empty())
            continue;
        osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
        osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
        vertices->reserve(trianglesOfMaterial[m].size() * 3);
        normals->reserve(trianglesOfMaterial[m].size() * 3);
        for (std::size_t t : trianglesOfMaterial[m])
        {
            const TriMesh::Triangle& tri = mesh.triangles[t];
            if (tri[0] >= mesh.vertices.size() || tri[1] >= mesh.vertices.size() || tri[2] >= mesh.vertices.size())
                continue;
            const Eigen::Vector3f& a = mesh.vertices[tri[0]];
            const Eigen::Vector3f& b = mesh.vertices[tri[1]];
            const Eigen::Vector3f& c = mesh.vertices[tri[2]];
            Eigen::Vector3f n = haveNormals ? mesh.normals[t] : (b - a).cross(c - a);
            if (n.squaredNorm() > 0.0f)
                n.normalize();
            for (const Eigen::Vector3f* v : {&a, &b, &c})
            {
                vertices->push_back(osg::Vec3(v->x(), v->y(), v->z()));
                normals->push_back(osg::Vec3(n.x(), n.y(), n.z()));
            }
        }
        osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
        geometry->setUseVertexBufferObjects(true);
        geometry->setVertexArray(vertices.get());
        geometry->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
        geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices->size())));
        const Material material = m < mesh.materials.size() ? mesh.materials[m] : Material{};
        applyMaterial(*geometry->getOrCreateStateSet(), makeMaterial(material), false);
        geode->addDrawable(geometry.get());
    }
    return geode;
}

osg::ref_ptr<osg::Node> buildMesh(const visualization::MeshItem& item,
                                  std::map<const TriMesh*, osg::ref_ptr<osg::Geode>>& cache)
{
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(toMatrix(item.pose));
    transform->setName(item.name);
    if (!item.mesh || item.mesh->empty())
        return transform;
    osg::ref_ptr<osg::Geode>& geode = cache[item.mesh.get()];
    if (!geode)
        geode = buildMeshGeode(*item.mesh);
    transform->addChild(geode.get());
    osg::StateSet* stateSet = nullptr;
    if (item.color)
    {
        stateSet = transform->getOrCreateStateSet();
        applyMaterial(*stateSet, makeMaterial(*item.color), true);
    }
    if (item.style == visualization::MeshStyle::Wireframe)
    {
        stateSet = transform->getOrCreateStateSet();
        stateSet->setAttributeAndModes(
            new osg::PolygonMode(osg::PolygonMode::FRONT_AND_BACK, osg::PolygonMode::LINE),
            osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
        stateSet->setAttributeAndModes(new osg::LineWidth(1.0f), osg::StateAttribute::ON);
    }
    return transform;
}

osg::ref_ptr<osg::Drawable> coloredShape(osg::Shape* shape, const Color& color)
{
    osg::ref_ptr<osg::ShapeDrawable> drawable = new osg::ShapeDrawable(shape);
    applyMaterial(*drawable->getOrCreateStateSet(), makeMaterial(color), false);
    return drawable;
}

osg::ref_ptr<osg::Node> buildFrame(const visualization::FrameItem& item)
{
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(toMatrix(item.pose));
    transform->setName(item.label);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    const float length = static_cast<float>(std::max(item.length, 1e-3));
    const float radius = length / 25.0f;
    const Color colors[3] = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 1.0f}};
    // osg::Cylinder runs along its local z; rotate it onto x, y and z.
    const osg::Quat rotations[3] = {osg::Quat(M_PI_2, osg::Vec3(0, 1, 0)), osg::Quat(-M_PI_2, osg::Vec3(1, 0, 0)),
                                    osg::Quat()};
    const osg::Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i)
    {
        osg::ref_ptr<osg::Cylinder> cylinder = new osg::Cylinder(axes[i] * (0.5f * length), radius, length);
        cylinder->setRotation(rotations[i]);
        geode->addDrawable(coloredShape(cylinder.get(), colors[i]).get());
    }
    if (!item.label.empty())
    {
        osg::ref_ptr<osgText::Text> text = new osgText::Text;
        text->setText(item.label);
        text->setCharacterSize(std::max(length / 4.0f, 4.0f));
        text->setAxisAlignment(osgText::Text::SCREEN);
        text->setPosition(osg::Vec3(radius * 2.0f, radius * 2.0f, radius * 2.0f));
        text->setColor(osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f));
        text->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
        geode->addDrawable(text.get());
    }
    transform->addChild(geode.get());
    return transform;
}

osg::ref_ptr<osg::Node> buildPoint(const visualization::PointItem& item)
{
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(
        osg::Matrixd::translate(item.position.x(), item.position.y(), item.position.z()));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(
        coloredShape(new osg::Sphere(osg::Vec3(), static_cast<float>(std::max(item.radius, 1e-3))), item.color).get());
    transform->addChild(geode.get());
    return transform;
}

osg::ref_ptr<osg::Geometry> buildLineGeometry(const visualization::LineItem& item)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    for (const Eigen::Vector3d& p : item.points)
        vertices->push_back(osg::Vec3(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
    colors->push_back(toVec4(item.color));
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(vertices.get());
    geometry->setColorArray(colors.get(), osg::Array::BIND_OVERALL);
    std::size_t count = vertices->size();
    if (!item.strip)
        count -= count % 2; // a trailing unpaired point has no segment
    geometry->addPrimitiveSet(
        new osg::DrawArrays(item.strip ? GL_LINE_STRIP : GL_LINES, 0, static_cast<GLsizei>(count)));
    osg::StateSet* stateSet = geometry->getOrCreateStateSet();
    stateSet->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    stateSet->setAttributeAndModes(new osg::LineWidth(static_cast<float>(std::max(item.width, 0.5))));
    if (item.color.a < 0.999f)
    {
        stateSet->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
        stateSet->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
    return geometry;
}

osg::ref_ptr<osg::Node> buildLine(const visualization::LineItem& item)
{
    // A transform like every other item, so updateTransforms() finds the same structure.
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform;
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(buildLineGeometry(item).get());
    transform->addChild(geode.get());
    return transform;
}

std::size_t itemCount(const visualization::DrawList& content)
{
    return content.meshes.size() + content.frames.size() + content.points.size() + content.lines.size();
}

} // namespace

osg::ref_ptr<osg::Node> toSceneGraph(const visualization::DrawList& content)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("simox DrawList");
    std::map<const TriMesh*, osg::ref_ptr<osg::Geode>> meshCache;
    for (const visualization::MeshItem& item : content.meshes)
        root->addChild(buildMesh(item, meshCache).get());
    for (const visualization::FrameItem& item : content.frames)
        root->addChild(buildFrame(item).get());
    for (const visualization::PointItem& item : content.points)
        root->addChild(buildPoint(item).get());
    for (const visualization::LineItem& item : content.lines)
        root->addChild(buildLine(item).get());
    return root;
}

bool updateTransforms(osg::Node& graph, const visualization::DrawList& content)
{
    osg::Group* root = graph.asGroup();
    if (!root || root->getNumChildren() != itemCount(content))
        return false;
    for (unsigned int i = 0; i < root->getNumChildren(); ++i)
    {
        if (!dynamic_cast<osg::MatrixTransform*>(root->getChild(i)))
            return false;
    }
    unsigned int child = 0;
    auto next = [&] { return static_cast<osg::MatrixTransform*>(root->getChild(child++)); };
    for (const visualization::MeshItem& item : content.meshes)
        next()->setMatrix(toMatrix(item.pose));
    for (const visualization::FrameItem& item : content.frames)
        next()->setMatrix(toMatrix(item.pose));
    for (const visualization::PointItem& item : content.points)
        next()->setMatrix(osg::Matrixd::translate(item.position.x(), item.position.y(), item.position.z()));
    for (const visualization::LineItem& item : content.lines)
    {
        osg::MatrixTransform* transform = next();
        transform->removeChildren(0, transform->getNumChildren());
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(buildLineGeometry(item).get());
        transform->addChild(geode.get());
    }
    return true;
}

void applyCamera(osg::Camera& target, const visualization::Camera& camera, int width, int height)
{
    // Simox cameras look along +z with +y down (OpenCV); OSG eye space looks along -z with +y up:
    // the view matrix is diag(1, -1, -1) * inverse(pose).
    Eigen::Isometry3d flip = Eigen::Isometry3d::Identity();
    flip.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    target.setViewMatrix(toMatrix(flip * camera.pose.inverse(Eigen::Isometry)));
    const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
    target.setProjectionMatrixAsPerspective(camera.verticalFieldOfViewDegrees, aspect, camera.nearPlane,
                                            camera.farPlane);
    // The near and far planes are the camera's, not fitted to the scene's bounds by OSG.
    target.setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    target.setViewport(0, 0, width, height);
}

osg::ref_ptr<osg::Group> addDefaultLighting(osg::ref_ptr<osg::Node> scene)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("simox lighting");
    osg::ref_ptr<osg::Light> light = new osg::Light(0);
    // Directional, from the eye towards the scene (eye space: the camera looks along -z).
    light->setPosition(osg::Vec4(0.0f, 0.0f, 1.0f, 0.0f));
    light->setAmbient(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    light->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
    light->setSpecular(osg::Vec4(0.3f, 0.3f, 0.3f, 1.0f));
    osg::ref_ptr<osg::LightSource> headlight = new osg::LightSource;
    headlight->setLight(light.get());
    headlight->setReferenceFrame(osg::LightSource::ABSOLUTE_RF); // fixed to the camera
    root->addChild(headlight.get());

    osg::StateSet* stateSet = root->getOrCreateStateSet();
    osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
    model->setAmbientIntensity(osg::Vec4(0.35f, 0.35f, 0.35f, 1.0f));
    // Meshes from CAD exports often have some inward normals; light both sides.
    model->setTwoSided(true);
    stateSet->setAttributeAndModes(model.get(), osg::StateAttribute::ON);
    stateSet->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    stateSet->setMode(GL_LIGHT0, osg::StateAttribute::ON);
    // Poses are rigid, but scaled frames would change normal lengths.
    stateSet->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    if (scene)
        root->addChild(scene.get());
    return root;
}

void setBackground(osg::Camera& target, const geometry::Color& background)
{
    target.setClearColor(toVec4(background));
    target.setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

} // namespace simox::osgviz
