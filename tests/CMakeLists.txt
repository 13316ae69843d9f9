include(GoogleTest)
# Unit tests of scene handling (core only: builds without the numerics).
file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
if(CORE_TESTS)
  add_executable(capillary_core_tests ${CORE_TESTS})
  target_link_libraries(capillary_core_tests PRIVATE capillary_core GTest::gtest_main)
  gtest_discover_tests(capillary_core_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS core)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/CMakeLists.txt)
  add_subdirectory(openfoam)
endif()
