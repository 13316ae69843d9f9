add_executable(capillary-run capillary-run.cpp)
target_link_libraries(capillary-run PRIVATE capillary CLI11::CLI11)
