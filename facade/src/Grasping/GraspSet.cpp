#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <iostream>
#include <sstream>

namespace VirtualRobot
{

GraspSet::GraspSet(const std::string& name, const std::string& robotType, const std::string& eef,
                   const std::vector<GraspPtr>& grasps)
    : name_(name), robotType_(robotType), eef_(eef)
{
    for (const GraspPtr& g : grasps)
        addGrasp(g);
}

bool GraspSet::isCompatibleGrasp(const GraspPtr& grasp) const
{
    return grasp && grasp->getRobotType() == robotType_ && grasp->getEefName() == eef_;
}

void GraspSet::addGrasp(const GraspPtr& grasp)
{
    THROW_VR_EXCEPTION_IF(!grasp, "GraspSet <" + name_ + ">: addGrasp with a null grasp");
    THROW_VR_EXCEPTION_IF(!isCompatibleGrasp(grasp),
                          "GraspSet <" + name_ + ">: expected a grasp for robot type <" +
                              robotType_ + "> and end effector <" + eef_ + ">, got <" +
                              grasp->getRobotType() + "> and <" + grasp->getEefName() + ">");
    THROW_VR_EXCEPTION_IF(hasGrasp(grasp->getName()), "GraspSet <" + name_ + ">: a grasp named <" +
                                                          grasp->getName() + "> already exists");
    grasps_.push_back(grasp);
}

void GraspSet::includeGrasps(const GraspSetPtr& other)
{
    if (!other)
        return;
    for (const GraspPtr& g : other->getGrasps())
        if (isCompatibleGrasp(g) && !hasGrasp(g->getName()))
            grasps_.push_back(g);
}

bool GraspSet::hasGrasp(const GraspPtr& grasp) const
{
    return std::find(grasps_.begin(), grasps_.end(), grasp) != grasps_.end();
}

bool GraspSet::hasGrasp(const std::string& name) const
{
    return getGrasp(name) != nullptr;
}

bool GraspSet::removeGrasp(const GraspPtr& grasp)
{
    auto it = std::find(grasps_.begin(), grasps_.end(), grasp);
    if (it == grasps_.end())
        return false;
    grasps_.erase(it);
    return true;
}

GraspPtr GraspSet::getGrasp(unsigned int i) const
{
    THROW_VR_EXCEPTION_IF(i >= grasps_.size(), "GraspSet <" + name_ + ">: grasp index " +
                                                   std::to_string(i) + " out of range (" +
                                                   std::to_string(grasps_.size()) + " grasps)");
    return grasps_[i];
}

GraspPtr GraspSet::getGrasp(const std::string& name) const
{
    for (const GraspPtr& g : grasps_)
        if (g->getName() == name)
            return g;
    return nullptr;
}

GraspSetPtr GraspSet::clone() const
{
    auto copy = std::make_shared<GraspSet>(name_, robotType_, eef_);
    for (const GraspPtr& g : grasps_)
        copy->grasps_.push_back(g->clone());
    return copy;
}

std::string GraspSet::toXML(int tabs) const
{
    const std::string t(static_cast<std::size_t>(std::max(tabs, 0)), '\t');
    std::ostringstream s;
    s << t << "<GraspSet name='" << name_ << "' RobotType='" << robotType_ << "' EndEffector='"
      << eef_ << "'>\n";
    for (const GraspPtr& g : grasps_)
        s << g->toXML(tabs + 1);
    s << t << "</GraspSet>\n";
    return s.str();
}

void GraspSet::print() const
{
    std::cout << "**** GraspSet <" << name_ << "> robot type <" << robotType_ << ">, end effector <"
              << eef_ << ">, " << grasps_.size() << " grasps\n";
    for (const GraspPtr& g : grasps_)
        g->print(false);
}

} // namespace VirtualRobot
