target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/xml_document.cpp)
