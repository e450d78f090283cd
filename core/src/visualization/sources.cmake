# Backend-neutral visualization: draw lists, cameras, PNG images, drawing a model at a RobotData. No GL here;
# the osg and coin plugins draw. zlib compresses the PNGs.
find_package(ZLIB REQUIRED)
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/draw_list.cpp
  ${CMAKE_CURRENT_LIST_DIR}/camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image.cpp
  ${CMAKE_CURRENT_LIST_DIR}/png_codec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_drawing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planning_drawing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/headless_display.cpp)
target_link_libraries(simox-core PRIVATE ZLIB::ZLIB)
