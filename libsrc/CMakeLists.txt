# Model libraries are shared: a case loads them by name (controlDict `libs`),
# and their static registrars fill the tables that live once in msphCore.
function(msph_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(${name} SHARED ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${name} PUBLIC ${ARG_LINK})
endfunction()

add_subdirectory(core)
add_subdirectory(particles)
add_subdirectory(kernels)
add_subdirectory(corrections)
add_subdirectory(turbulence)
add_subdirectory(interaction)
add_subdirectory(timeSchemes)
add_subdirectory(boundaries)
add_subdirectory(sampling)
add_subdirectory(vtk)
