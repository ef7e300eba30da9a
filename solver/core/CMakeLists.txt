# freerun_solver_core: fields, boundary conditions, fvm/fvc operators, linear algebra
# (own Krylov solvers on the LDU matrix; hypre BoomerAMG through MPI).
file(GLOB FREERUN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_solver_core ${FREERUN_CORE_SOURCES})
target_include_directories(freerun_solver_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(freerun_solver_core SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR}
  ${HYPRE_INCLUDE_DIR})
target_link_libraries(freerun_solver_core PUBLIC freerun_mesh OpenMP::OpenMP_CXX
  PRIVATE MPI::MPI_CXX ${HYPRE_LIBRARY})
