add_executable(capillary-run capillary-run.cpp)
target_link_libraries(capillary-run PRIVATE capillary CLI11::CLI11)
add_executable(capillary-bench-pressure capillary-bench-pressure.cpp)
target_link_libraries(capillary-bench-pressure PRIVATE capillary CLI11::CLI11)
