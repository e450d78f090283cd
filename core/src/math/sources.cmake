target_sources(simox-core PRIVATE ${CMAKE_CURRENT_LIST_DIR}/pose.cpp)
