#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <map>
#include <VirtualRobot/export.h>
#include <string>
#include <utility>
#include <vector>

namespace VirtualRobot
{

/// A named map of joint values (node name -> rad or mm) for one robot, plus an optional TCP.
///
/// Holds its robot weakly, so configurations stored anywhere never keep a robot alive.
class SIMOX_FACADE_EXPORT RobotConfig
{
  public:
    struct Configuration
    {
        std::string name;
        float value = 0.0f;
    };

    RobotConfig(const RobotWeakPtr& robot, const std::string& name);
    RobotConfig(const RobotWeakPtr& robot, const std::string& name,
                const std::vector<Configuration>& configs, const std::string& tcpName = "");
    RobotConfig(const RobotWeakPtr& robot, const std::string& name,
                const std::map<std::string, float>& values, const std::string& tcpName = "");

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }
    /// Null when the robot is gone.
    RobotPtr getRobot() const { return robot_.lock(); }

    /// Sets (or adds) a node's value. Returns false, and changes nothing, when the robot has no
    /// node of that name.
    bool setConfig(const std::string& nodeName, float value);
    bool setConfig(const RobotNodePtr& node, float value);
    bool setConfig(const Configuration& c) { return setConfig(c.name, c.value); }
    bool hasConfig(const std::string& nodeName) const;
    /// The stored value; throws VirtualRobotException when the node has none.
    float getConfig(const std::string& nodeName) const;
    /// Node names with values, in the order they were added.
    std::vector<std::string> getNodeNames() const;
    std::vector<RobotNodePtr> getNodes() const;
    std::map<std::string, float> getRobotNodeJointValueMap() const;

    void setTCP(const std::string& tcpName) { tcpName_ = tcpName; }
    bool hasTCP() const { return !tcpName_.empty(); }
    const std::string& getTCPName() const { return tcpName_; }
    /// Null when no TCP is set or the robot is gone.
    RobotNodePtr getTCP() const;

    /// Applies the values to the robot (one pose update). False when the robot is gone.
    bool setJointValues();
    /// Applies the values (by node name) to another robot, e.g. a clone.
    bool setJointValues(const RobotPtr& robot) const;

    RobotConfigPtr clone(const RobotPtr& newRobot = {}) const;
    /// <Configuration name='...'> with one <Node name unit='radian' value/> per entry.
    std::string toXML(int tabs = 0) const;
    static std::string createXMLString(const std::map<std::string, float>& values,
                                       const std::string& name, const std::string& tcpName = "",
                                       int tabs = 0);
    void print() const;

  private:
    RobotWeakPtr robot_;
    std::string name_;
    std::string tcpName_;
    std::vector<std::pair<std::string, float>> values_;
};

} // namespace VirtualRobot
