#pragma once
// Saba::RrtWorkspaceVisualization (manual 4.1.4): trees, paths and configurations of a CSpace
// drawn in workspace, at the TCP's positions, as a backend-neutral DrawList. The Coin and OSG
// classes of the visualization plugins (CoinRrtWorkspaceVisualization, OSGRrtWorkspaceVisualization)
// turn it into their scene graphs.

#include <MotionPlanning/Saba.h>
#include <VirtualRobot/export.h>

#include <simox/model/types.hpp>
#include <simox/planning/planner_data.hpp>
#include <simox/visualization/draw_list.hpp>

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace Saba
{

/// Collects what addTree / addCSpacePath / addConfiguration draw. Each call maps configurations
/// through the forward kinematics of the engine (the robot's current values for the joints
/// outside the node set, its base pose) and never changes the robot's joints (Simox set them).
class SIMOX_FACADE_EXPORT RrtWorkspaceVisualization
{
  public:
    /// Simox's colour sets: nodes in the set's colour, lines grey; eCustom yellow nodes until
    /// setCustomColor().
    enum ColorSet
    {
        eRed,
        eGreen,
        eBlue,
        eCustom
    };

    /// The node set is the CSpace's. Throws VirtualRobotException for a null robot or CSpace, or
    /// a CSpace of another robot; an unknown TCP name is reported by the add calls (false).
    RrtWorkspaceVisualization(VirtualRobot::RobotPtr robot, CSpacePtr cspace,
                              const std::string& TCPName);
    /// Without a CSpace: configurations are values of `robotNodeSet`.
    RrtWorkspaceVisualization(VirtualRobot::RobotPtr robot,
                              VirtualRobot::RobotNodeSetPtr robotNodeSet, const std::string& TCPName);
    virtual ~RrtWorkspaceVisualization();

    /// Clears everything added.
    virtual void reset();

    /// Nodes traced from now on (what was added stays). A name the robot lacks makes the add
    /// calls return false.
    void setTCPName(const std::string& TCPName);
    const std::string& getTCPName() const { return tcpName_; }

    /// The path's TCP trace (densified in joint space so it follows the real TCP motion) with a
    /// sphere at each of its configurations. False (nothing added) for a null path, a path of
    /// another dimension, or no TCP.
    virtual bool addCSpacePath(CSpacePathPtr path, ColorSet colorSet = eBlue);
    /// lineSize in pixels, nodeSize the spheres' radius in mm (Simox's defaults); renderComplexity
    /// is kept for the manual's calls, the backends tessellate spheres themselves.
    virtual void setPathStyle(float lineSize = 4.0f, float nodeSize = 15.0f,
                              float renderComplexity = 1.0f);

    /// The tree's edges parent -> child as TCP segments, a sphere at each node. False for a null
    /// tree, a tree of another dimension, a parent id out of range, or no TCP.
    virtual bool addTree(CSpaceTreePtr tree, ColorSet colorSet = eRed);
    virtual void setTreeStyle(float lineSize = 1.0f, float nodeSize = 15.0f,
                              float renderComplexity = 0.1f);

    /// A sphere at the TCP of `c`, of radius pathNodeSize * nodeSizeFactor. False for a
    /// configuration of another dimension or no TCP.
    virtual bool addConfiguration(const Eigen::VectorXf& c, ColorSet colorSet = eGreen,
                                  float nodeSizeFactor = 1.0f);

    /// The eCustom colours (0..1). Does not change what was added.
    virtual void setCustomColor(float nodeR, float nodeG, float nodeB, float lineR = 0.5f,
                                float lineG = 0.5f, float lineB = 0.5f);

    /// Everything added so far, in world coordinates (mm).
    const simox::visualization::DrawList& getDrawList() const { return drawList_; }
    /// Changes with every add and reset (for the backends' rebuild-on-change).
    unsigned long getRevision() const { return revision_; }

  protected:
    struct RenderColors
    {
        float nodeR, nodeG, nodeB, lineR, lineG, lineB;
    };

    VirtualRobot::RobotPtr robot;
    CSpacePtr cspace;
    VirtualRobot::RobotNodeSetPtr robotNodeSet;
    float pathLineSize = 4.0f, pathNodeSize = 15.0f, pathRenderComplexity = 1.0f;
    float treeLineSize = 1.0f, treeNodeSize = 15.0f, treeRenderComplexity = 0.1f;
    std::map<ColorSet, RenderColors> colors;

  private:
    void init();
    bool ready(long dimension) const;
    simox::planning::State toState(const Eigen::VectorXf& config) const;

    std::string tcpName_;
    simox::model::NodeIndex tcp_ = -1;
    std::vector<simox::model::NodeIndex> joints_;
    simox::visualization::DrawList drawList_;
    unsigned long revision_ = 0;
};

using RrtWorkspaceVisualizationPtr = std::shared_ptr<RrtWorkspaceVisualization>;

} // namespace Saba
