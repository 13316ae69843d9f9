# Physics tests of the solver: each states the analytic or reference answer and its
# tolerance. They link the full library and run small scenes (seconds each).
file(GLOB PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(capillary_physics_tests ${PHYSICS_TESTS} test_main.cpp)
target_link_libraries(capillary_physics_tests PRIVATE capillary GTest::gtest Eigen3::Eigen)
gtest_discover_tests(capillary_physics_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS physics)
