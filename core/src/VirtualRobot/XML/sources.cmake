target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/xml_reading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/default_mesh_loaders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RobotIO.cpp)
