# The verification harness (scripts/verify.py, scripts/foam/capfoam): its arithmetic
# against written-down answers; docs/validation.md + README's summary matching
# results/*.json; the documents free of history (dates, commit hashes). Label: verify.
add_test(NAME verify_harness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_verification.py -v)
add_test(NAME verify_docs_current
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/verify.py --render --check)
add_test(NAME verify_docs_history_free COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_docs.py -v)
set_tests_properties(verify_harness verify_docs_current verify_docs_history_free
  PROPERTIES LABELS verify TIMEOUT 120)
# scripts/bench.py: its arithmetic, and docs/performance.md matching results/bench.json.
add_test(NAME bench_harness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bench.py -v)
add_test(NAME bench_docs_current
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/bench.py --render --check)
set_tests_properties(bench_harness bench_docs_current PROPERTIES LABELS verify TIMEOUT 120)
# The channel-flow profile reader (capfoam/channel.py) against a written-down field.
add_test(NAME verify_channel COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_channel.py -v)
set_tests_properties(verify_channel PROPERTIES LABELS verify TIMEOUT 120)
