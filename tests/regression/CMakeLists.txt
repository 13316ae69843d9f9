# Regression tests: each case in cases/ runs under ctest and its final metrics are compared
# with references/<case>.json within the tolerances stored there (run_case.py). After an
# intended change of results: scripts/regenerate_references.sh, review the diff, commit.
add_executable(capillary-frame-metrics frame_metrics.cpp)
target_link_libraries(capillary-frame-metrics PRIVATE OpenVDB::openvdb)
file(GLOB _cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.yaml)
foreach(_case ${_cases})
  get_filename_component(_name ${_case} NAME_WE)
  add_test(NAME regression_${_name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py
            --driver $<TARGET_FILE:capillary-run>
            --frame-metrics $<TARGET_FILE:capillary-frame-metrics> ${_case})
  set_tests_properties(regression_${_name} PROPERTIES LABELS regression TIMEOUT 120
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
