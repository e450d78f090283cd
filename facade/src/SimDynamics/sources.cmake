# SimDynamics (issue 17): DynamicsWorld, DynamicsRobot, DynamicsObject over simox::physics.
target_sources(simox-virtualrobot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/DynamicsWorld.cpp)
