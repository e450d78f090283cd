#pragma once
// Shared by the collision-world tests and benchmark checks: a small robot of boxes whose
// distances are known by hand, ArmarIII's collision model, random configurations, and the
// brute-force reference (every checked pair straight through the backend).

#include "box_bot.hpp"
#include "shared_data.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/collision/collision_world.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/random_configuration.hpp>

#include <random>
#include <string>

namespace simox::test
{

inline std::shared_ptr<const model::RobotModel> boxBot(bool sideIgnoresUpper)
{
    return VirtualRobot::RobotIO::createRobotFromString(boxBotXml(sideIgnoresUpper))->modelPtr();
}

/// Uniform within the joint limits (a turn for limitless joints), poses updated.
inline void randomConfiguration(const model::RobotModel& robot, std::mt19937_64& generator,
                                model::RobotData& data)
{
    model::randomConfiguration(robot, generator, data.q);
    model::forwardKinematics(robot, data);
}

/// Every pair of `pairs` straight through the backend: the colliding pairs, sorted.
inline std::vector<collision::BodyPair> bruteForcePairs(const collision::CollisionWorld& world,
                                                        const collision::PairSet& pairs,
                                                        const model::RobotData& data)
{
    std::vector<collision::BodyPair> hits;
    for (const collision::BodyPair& pair : pairs.pairs())
        if (world.backend()
                .collide(*world.body(pair.first).model, world.bodyPose(pair.first, data),
                         *world.body(pair.second).model, world.bodyPose(pair.second, data), {})
                .collision)
            hits.push_back(pair);
    return hits;
}

/// The minimum distance over every pair of `pairs`, straight through the backend.
inline double bruteForceDistance(const collision::CollisionWorld& world,
                                 const collision::PairSet& pairs, const model::RobotData& data)
{
    double best = std::numeric_limits<double>::infinity();
    for (const collision::BodyPair& pair : pairs.pairs())
        best = std::min(best, world.backend()
                                  .distance(*world.body(pair.first).model,
                                            world.bodyPose(pair.first, data),
                                            *world.body(pair.second).model,
                                            world.bodyPose(pair.second, data), {})
                                  .distance);
    return best;
}

} // namespace simox::test
