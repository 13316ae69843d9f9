# Physics tests of the solver: each states the analytic or reference answer and its
# tolerance. They link the full library and run small scenes. Two executables: the
# tests that take seconds (label physics) and those that take minutes (label
# physics_long, which ctest's label regexes `physics` and `long` both match: CI runs
# -LE long and leaves them out, `scripts/test.sh --long` runs them; each of their claims
# is also a case of scripts/verify.py, whose --full mode measures it at two resolutions).
file(GLOB PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM PHYSICS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
set(PHYSICS_LONG_TESTS
  test_contact_sweep.cpp     # three 10 m/s blades, minutes each
  test_puddle.cpp            # cases/puddle
  test_sessile_drop.cpp      # cases/sessile-drop
  test_sessile_galilean.cpp  # cases/sessile-galilean
  test_slot_meniscus.cpp)    # cases/slot-meniscus
list(TRANSFORM PHYSICS_LONG_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM PHYSICS_TESTS ${PHYSICS_LONG_TESTS})

foreach(_exe capillary_physics_tests capillary_physics_long_tests)
  if(_exe STREQUAL capillary_physics_tests)
    add_executable(${_exe} ${PHYSICS_TESTS} test_main.cpp)
    set(_labels physics)
    set(_timeout 600)
  else()
    add_executable(${_exe} ${PHYSICS_LONG_TESTS} test_main.cpp)
    set(_labels physics_long)  # one label (the discovery drops lists): -L physics and -L long match it
    set(_timeout 1500)
  endif()
  target_link_libraries(${_exe} PRIVATE capillary GTest::gtest Eigen3::Eigen)
  gtest_discover_tests(${_exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${_labels}" TIMEOUT ${_timeout})
endforeach()
