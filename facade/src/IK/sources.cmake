# The manual's kinematics classes (VirtualRobot/IK) and MathTools.
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/JacobiProvider.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DifferentialIK.cpp
  ${CMAKE_CURRENT_LIST_DIR}/AdvancedIKSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GenericIKSolver.cpp)
get_filename_component(SIMOX_MATHTOOLS_SOURCE ${CMAKE_CURRENT_LIST_DIR}/../MathTools.cpp ABSOLUTE)
target_sources(simox-virtualrobot PRIVATE ${SIMOX_MATHTOOLS_SOURCE})
target_sources(simox-virtualrobot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/HierarchicalIK.cpp)
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/CoMIK.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SupportPolygon.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FeetPosture.cpp)
