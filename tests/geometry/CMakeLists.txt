# Geometry tests: mesh input and checks, mesh signed distance bands. The real meshes
# (head.off, man.off) are the ones scripts/setup.sh extracts from Debian's libcgal-demo.
set(CAPILLARY_MESH_DIR ${PROJECT_SOURCE_DIR}/build/data/meshes CACHE PATH
  "directory holding head.off and man.off (scripts/setup.sh extracts them)")
file(GLOB GEOMETRY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(capillary_geometry_tests ${GEOMETRY_TESTS})
target_link_libraries(capillary_geometry_tests PRIVATE capillary GTest::gtest_main)
target_compile_definitions(capillary_geometry_tests PRIVATE
  CAPILLARY_MESH_DIR="${CAPILLARY_MESH_DIR}")
gtest_discover_tests(capillary_geometry_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)
