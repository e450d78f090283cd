# bench_xml_parse: simox::xml::Document::parse time (the timing that used to be asserted in
# tests/unit_xml; unit tests assert no times).
add_executable(bench_xml_parse bench_xml_parse.cpp)
target_link_libraries(bench_xml_parse PRIVATE Simox::core)
target_compile_definitions(bench_xml_parse PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}")
simox_project_target(bench_xml_parse)
