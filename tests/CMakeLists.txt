include(GoogleTest)
# Unit tests of scene handling (core only: builds without the numerics).
file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
if(CORE_TESTS)
  add_executable(capillary_core_tests ${CORE_TESTS})
  target_link_libraries(capillary_core_tests PRIVATE capillary_core GTest::gtest_main)
  gtest_discover_tests(capillary_core_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS core)
endif()

# geometry: mesh input and checks, mesh signed distance (label geometry).
add_subdirectory(geometry)

# physics: solver tests with analytic answers; mpi: tests run under mpiexec with their
# rank count; cli: the drivers' command-line behaviour; regression: small cases compared
# with stored metrics; openfoam: the interFoam cases and the comparison tooling; verify:
# the verification harness (scripts/verify.py) and the docs it renders.
foreach(area physics mpi cli regression openfoam verify)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The sources as .clang-format writes them (label format): `clang-format -i` on the
# files it names fixes a failure.
find_program(CAPILLARY_CLANG_FORMAT clang-format)
if(CAPILLARY_CLANG_FORMAT)
  file(GLOB_RECURSE _formatted CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/lib/*.h ${PROJECT_SOURCE_DIR}/lib/*.cpp
    ${PROJECT_SOURCE_DIR}/drivers/*.h ${PROJECT_SOURCE_DIR}/drivers/*.cpp
    ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  add_test(NAME clang_format_current
    COMMAND ${CAPILLARY_CLANG_FORMAT} --dry-run --Werror ${_formatted})
  set_tests_properties(clang_format_current PROPERTIES LABELS format TIMEOUT 120)
endif()
