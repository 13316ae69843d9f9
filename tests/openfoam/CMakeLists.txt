# OpenFOAM interFoam cross-check (issue 5): a smoke run of every case — blockMesh,
# checkMesh and 5 interFoam time steps on a clean copy under this build tree — plus the
# metric code's tests against analytic spherical caps.  Label: openfoam.
#   ctest -L openfoam            (about 50 s of CPU in all; 40 s to 2.5 min on 2 busy cores)
# Needs Debian's openfoam (interFoam on PATH), python3-vtk9, python3-openvdb, numpy.
find_program(CAPILLARY_INTERFOAM interFoam)
set(CAPFOAM_PYTHON /usr/bin/python3)
if(NOT CAPILLARY_INTERFOAM)
  message(STATUS "interFoam not found: OpenFOAM cross-check tests are not registered")
  return()
endif()

set(capfoam_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(capfoam_env "WM_PROJECT_DIR=/usr/share/openfoam;FOAM_ETC=/usr/share/openfoam/etc;CAPFOAM_TEST_WORK=${capfoam_work}/metrics")

# CASE[:VARIANT] — every case's default variant, each variant that switches the
# contact-angle model or the mesh (the angle variants only change a number).
set(capfoam_smoke
  capillary-rise capillary-rise:dynamic
  sessile-drop sessile-drop:theta60-dynamic sessile-drop:theta60-wedge
  static-drop oscillating-drop
  inclined-drop inclined-drop:dynamic)
foreach(spec IN LISTS capfoam_smoke)
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 case)
  set(args ${case})
  set(name ${case})
  list(LENGTH parts n)
  if(n GREATER 1)
    list(GET parts 1 variant)
    list(APPEND args --variant ${variant})
    set(name ${case}-${variant})
  endif()
  add_test(NAME openfoam_${name}_smoke
    COMMAND ${CAPFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/smoke_case.py ${args} --work ${capfoam_work}/smoke)
  set_tests_properties(openfoam_${name}_smoke PROPERTIES LABELS openfoam TIMEOUT 120
    ENVIRONMENT "${capfoam_env}" FIXTURES_SETUP openfoam_${name}_smoke_run)
endforeach()

# run_capillary.py + compare.py on the static-drop smoke run: the report is written with
# capillary's side present or marked missing (today: "cannot run case ... yet").
add_test(NAME openfoam_compare_smoke
  COMMAND ${CAPFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_smoke.py static-drop --work ${capfoam_work}/smoke)
set_tests_properties(openfoam_compare_smoke PROPERTIES LABELS openfoam TIMEOUT 120
  ENVIRONMENT "${capfoam_env}" FIXTURES_REQUIRED openfoam_static-drop_smoke_run)

# The same on capillary-rise: one frame of this solver (~210 substeps), whose pressure
# gives the closed reservoir's level (case.json reservoir_probe; checked hydrostatic).
add_test(NAME openfoam_compare_smoke_rise
  COMMAND ${CAPFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_smoke.py capillary-rise --work ${capfoam_work}/smoke)
set_tests_properties(openfoam_compare_smoke_rise PROPERTIES LABELS openfoam TIMEOUT 600
  ENVIRONMENT "${capfoam_env}" FIXTURES_REQUIRED openfoam_capillary-rise_smoke_run)

# decomposePar + mpiexec -np 2 + reconstructPar on one case.
add_test(NAME openfoam_capillary-rise_smoke_np2
  COMMAND ${CAPFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/smoke_case.py capillary-rise --np 2 --work ${capfoam_work}/smoke-np2)
set_tests_properties(openfoam_capillary-rise_smoke_np2 PROPERTIES LABELS openfoam TIMEOUT 120
  PROCESSORS 2 ENVIRONMENT "${capfoam_env}")

add_test(NAME openfoam_metrics
  COMMAND ${CAPFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_metrics.py -v)
set_tests_properties(openfoam_metrics PROPERTIES LABELS openfoam TIMEOUT 120
  ENVIRONMENT "${capfoam_env}")

# The capillary column filled from stand-in frames (analytic caps as .vdb level sets).
add_test(NAME openfoam_compare_fake_capillary
  COMMAND ${CAPFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_smoke.py sessile-drop --fake-capillary
          --work ${capfoam_work}/smoke)
set_tests_properties(openfoam_compare_fake_capillary PROPERTIES LABELS openfoam TIMEOUT 120
  ENVIRONMENT "${capfoam_env}" FIXTURES_REQUIRED openfoam_sessile-drop_smoke_run)
