#pragma once
// Simox robot XML -> RobotModelBuilder -> RobotModel. Internal to the library.

#include "xml_reading.hpp"

#include <VirtualRobot/XML/RobotIO.h>

#include <simox/model/robot_model.hpp>

#include <memory>
#include <string>
#include <vector>

namespace VirtualRobot::xmlio
{

class MeshCache;

/// Reads one robot definition (and, recursively, the files it imports).
class RobotReader
{
public:
    RobotReader(const RobotIO::LoadOptions& options, const simox::WarningSink& warnings);
    ~RobotReader();

    /// Reads the <Robot> (or <Model>) element of `document`, resolving relative names from basePath.
    std::shared_ptr<const simox::model::RobotModel> read(const simox::xml::Document& document,
                                                         const std::string& basePath, const std::string& filename);

private:
    simox::model::RobotModelBuilder readBuilder(const simox::xml::Document& document, const std::string& basePath,
                                                const std::string& filename);
    void readNode(const Element& e, simox::model::RobotModelBuilder& builder, const PathContext& context);
    void readJoint(const Element& e, simox::model::Node& node);
    void readSensor(const Element& e, const std::string& nodeName, simox::model::RobotModelBuilder& builder,
                    const PathContext& context);
    void readChildFromRobot(const Element& e, simox::model::RobotModelBuilder::NodeEntry& parent,
                            simox::model::RobotModelBuilder& builder, const PathContext& context);
    void readNodeSet(const Element& e, simox::model::RobotModelBuilder& builder);
    void readEndEffector(const Element& e, simox::model::RobotModelBuilder& builder);
    void loadMeshes(simox::model::RobotModelBuilder& builder);

    RobotIO::LoadOptions options_;
    simox::WarningSink warnings_;
    std::unique_ptr<MeshCache> meshes_;
    std::vector<std::string> includeStack_;
    int unnamedSetCounter_ = 0;
    int unnamedNodeCounter_ = 0;
};

/// The mesh loaders the manual's default calls use: built-ins plus default-location plugins.
const simox::geometry::MeshLoaderSet& defaultMeshLoaders();
/// The config's `[mesh-loader] strict` (false when not set).
bool defaultStrictMeshLoading();

/// Loads the mesh of a GeometrySpec (files or primitives); errors go to `onError`.
void loadGeometrySpec(simox::model::GeometrySpec& spec, const simox::geometry::MeshLoaderSet& loaders,
                      MeshCache* cache, const std::function<void(const std::string&)>& onError,
                      const simox::WarningSink& warnings);

/// A cache of loaded mesh files for one load (ArmarIII references some files several times).
class MeshCache
{
public:
    std::shared_ptr<const simox::geometry::TriMesh> find(const std::string& key) const;
    void put(const std::string& key, std::shared_ptr<const simox::geometry::TriMesh> mesh);

private:
    std::vector<std::pair<std::string, std::shared_ptr<const simox::geometry::TriMesh>>> entries_;
};

} // namespace VirtualRobot::xmlio
