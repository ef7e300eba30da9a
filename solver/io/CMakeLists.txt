# freerun_io: decks, VTK/CSV/JSON output (depends on mesh only).
file(GLOB FREERUN_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_io ${FREERUN_IO_SOURCES})
target_include_directories(freerun_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_io PUBLIC freerun_mesh yaml-cpp::yaml-cpp
  VTK::IOXML VTK::IOParallelXML)
