# The manual's GraspStudio (namespace GraspStudio, headers under GraspPlanning/): thin wrappers
# over simox::grasping.
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/BasicGraspQualityMeasure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GraspQualityMeasureWrenchSpace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ApproachMovementSurfaceNormal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GenericGraspPlanner.cpp)
