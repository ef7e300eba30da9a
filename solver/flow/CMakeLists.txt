# freerun_flow: pressure-velocity coupling (SIMPLE, SIMPLEC, PIMPLE), forces.
file(GLOB FREERUN_FLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_flow ${FREERUN_FLOW_SOURCES})
target_include_directories(freerun_flow PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_flow PUBLIC freerun_solver_core)
