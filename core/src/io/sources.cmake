target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/load_options.cpp
  ${CMAKE_CURRENT_LIST_DIR}/xml_reading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_loading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/urdf_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/srdf_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mjcf_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/urdf_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_writer.cpp)
