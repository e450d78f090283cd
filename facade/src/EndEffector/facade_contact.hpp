#pragma once

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <simox/grasping/close_actors.hpp>

namespace VirtualRobot
{

/// The facade's contact of an engine contact: the distance and points converted to float, the
/// objects given by the caller (only it knows which facade objects the engine's indices name).
inline EndEffector::ContactInfo facadeContact(const simox::grasping::ContactInfo& c,
                                              EndEffectorPtr eef, EndEffectorActorPtr actor,
                                              RobotNodePtr robotNode, SceneObjectPtr obstacle)
{
    EndEffector::ContactInfo contact;
    contact.eef = std::move(eef);
    contact.actor = std::move(actor);
    contact.robotNode = std::move(robotNode);
    contact.obstacle = std::move(obstacle);
    contact.distance = static_cast<float>(c.distance);
    contact.contactPointFingerLocal = c.contactPointFingerLocal.cast<float>();
    contact.contactPointObstacleLocal = c.contactPointObstacleLocal.cast<float>();
    contact.contactPointFingerGlobal = c.contactPointFingerGlobal.cast<float>();
    contact.contactPointObstacleGlobal = c.contactPointObstacleGlobal.cast<float>();
    contact.approachDirectionGlobal = c.approachDirectionGlobal.cast<float>();
    return contact;
}

} // namespace VirtualRobot
