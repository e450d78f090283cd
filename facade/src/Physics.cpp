#include <VirtualRobot/Physics.h>
#include <sstream>

namespace VirtualRobot
{

Physics::Physics(const simox::model::Physics& engine)
    : massKg(static_cast<float>(engine.massKg)),
      comLocation(engine.comLocation == simox::model::Physics::CoMLocation::VisualizationBBoxCenter
                      ? eVisuBBoxCenter
                      : eCustom),
      localCoM(engine.localCoM.cast<float>()), inertiaMatrix(engine.inertia.cast<float>()),
      ignoreCollisions(engine.ignoreCollision), friction(static_cast<float>(engine.friction))
{
    using Engine = simox::model::Physics::SimulationType;
    switch (engine.simulationType)
    {
    case Engine::Dynamic:
        simType = eDynamic;
        break;
    case Engine::Static:
        simType = eStatic;
        break;
    case Engine::Kinematic:
        simType = eKinematic;
        break;
    case Engine::Unknown:
        simType = eUnknown;
        break;
    }
}

simox::model::Physics Physics::toEngine() const
{
    simox::model::Physics p;
    p.massKg = massKg;
    p.comLocation = comLocation == eVisuBBoxCenter
                        ? simox::model::Physics::CoMLocation::VisualizationBBoxCenter
                        : simox::model::Physics::CoMLocation::Custom;
    p.localCoM = localCoM.cast<double>();
    p.inertia = inertiaMatrix.cast<double>();
    p.inertiaGiven = true;
    p.ignoreCollision = ignoreCollisions;
    p.friction = friction;
    p.specified = true;
    using Engine = simox::model::Physics::SimulationType;
    switch (simType)
    {
    case eDynamic:
        p.simulationType = Engine::Dynamic;
        break;
    case eStatic:
        p.simulationType = Engine::Static;
        break;
    case eKinematic:
        p.simulationType = Engine::Kinematic;
        break;
    case eUnknown:
        p.simulationType = Engine::Unknown;
        break;
    }
    return p;
}

std::string Physics::toString() const
{
    std::ostringstream s;
    s << "mass " << massKg << " kg, CoM (" << localCoM.transpose() << ") mm"
      << (comLocation == eVisuBBoxCenter ? " (bounding box centre)" : "");
    if (!ignoreCollisions.empty())
    {
        s << ", ignores collisions with";
        for (const std::string& n : ignoreCollisions)
            s << ' ' << n;
    }
    return s.str();
}

} // namespace VirtualRobot
