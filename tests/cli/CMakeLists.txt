# capillary-run's command-line behaviour: bad scenes rejected before anything is
# written, the default scene's outputs, the diagnostic grids, and docs/scene-reference.md
# matching --help-scene --format markdown (test_cli.py states each assertion). One ctest
# test per case, label cli.
set(_cli ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py)
foreach(_case
    BadInput.test_unknown_key BadInput.test_wrong_type BadInput.test_negative_dx
    BadInput.test_missing_file BadInput.test_memory BadInput.test_unknown_set_key
    BadInput.test_unknown_option BadInput.test_mesh_missing
    BadInput.test_mesh_unscaled BadInput.test_mesh_keyframe_order Help.test_help_scene
    Help.test_help_scene_unknown_format Help.test_scene_reference_is_current DefaultScene.test_default_scene
    DiagnosticGrids.test_wetting_scene_writes_the_contact_angle_stage_grids)
  string(REGEX REPLACE ".*\\.test_" "cli_" _name ${_case})
  add_test(NAME ${_name} COMMAND /usr/bin/python3 ${_cli} -v ${_case})
  set_tests_properties(${_name} PROPERTIES LABELS cli TIMEOUT 300
    ENVIRONMENT "CAPILLARY_RUN=$<TARGET_FILE:capillary-run>;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
