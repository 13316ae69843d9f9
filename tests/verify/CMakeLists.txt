# The verification harness (scripts/verify.py, scripts/foam/capfoam): its arithmetic
# against written-down answers, and docs/validation.md + README's summary matching
# results/*.json. Label: verify.
add_test(NAME verify_harness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_verification.py -v)
add_test(NAME verify_docs_current
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/verify.py --render --check)
set_tests_properties(verify_harness verify_docs_current PROPERTIES LABELS verify TIMEOUT 120)
