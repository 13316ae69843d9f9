# capillary_core: scene description, errors, logging, timers (no numerics dependencies),
# so that scene validation builds and tests on its own.
file(GLOB CAPILLARY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capillary/core/*.cpp)
add_library(capillary_core STATIC ${CAPILLARY_CORE_SOURCES})
target_include_directories(capillary_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capillary_core PUBLIC yaml-cpp fmt::fmt spdlog::spdlog)
target_compile_options(capillary_core PRIVATE -Wall -Wextra)
target_compile_definitions(capillary_core PUBLIC CAPILLARY_VERSION="${PROJECT_VERSION}")

# capillary: the solver (grid, geometry, level sets, particles, PETSc systems, the substep).
file(GLOB CAPILLARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/grid/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/levelset/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/particles/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/solvers/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary/io/*.cpp)
add_library(capillary STATIC ${CAPILLARY_SOURCES})
target_include_directories(capillary PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capillary PUBLIC capillary_core PkgConfig::PETSC MPI::MPI_CXX
  OpenVDB::openvdb TBB::tbb nlohmann_json::nlohmann_json CGAL::CGAL Eigen3::Eigen)
target_compile_options(capillary PRIVATE -Wall -Wextra -Wno-deprecated-declarations)
