# The solver loop is a static library so the tests can drive it in-process.
add_library(msphFoamSolver STATIC SphSolver.cpp)
target_include_directories(msphFoamSolver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(msphFoamSolver PUBLIC msphParticles msphInteraction msphTimeSchemes OpenMP::OpenMP_CXX)
add_executable(msphFoam msphFoam.cpp)
target_link_libraries(msphFoam PRIVATE msphFoamSolver)
