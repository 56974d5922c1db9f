find_package(GTest REQUIRED)
include(GoogleTest)

# One main for every unit test (main.cpp says why it sets the threads).
add_library(msphTestMain STATIC main.cpp)
target_link_libraries(msphTestMain PUBLIC msphCore GTest::gtest OpenMP::OpenMP_CXX)

function(msph_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} msphTestMain)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
    ENVIRONMENT "MSPH_PROJECT_DIR=${CMAKE_SOURCE_DIR}"
    ENVIRONMENT_MODIFICATION "LD_LIBRARY_PATH=path_list_prepend:${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

# A user's own model library, built against the installed headers and loaded
# by name through LD_LIBRARY_PATH, as the README tells users to do.
add_library(msphTestUserModel SHARED core/UserModel.cpp)
target_link_libraries(msphTestUserModel PRIVATE msphParticles)
set_target_properties(msphTestUserModel PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

msph_unit_test(testCore SOURCES core/testDictionary.cpp core/testRegistry.cpp core/testFieldIO.cpp core/testThreadTuner.cpp LINK msphParticles)
add_dependencies(testCore msphTestUserModel)
msph_unit_test(testKernels SOURCES kernels/testKernels.cpp kernels/testLatticeStability.cpp LINK msphKernels)
msph_unit_test(testParticles SOURCES particles/testCellList.cpp particles/testParticles.cpp LINK msphParticles)
msph_unit_test(testSolver SOURCES solver/testStillWater.cpp solver/testRotatingPatch.cpp solver/testNeighbours.cpp solver/testWalls.cpp solver/testSettle.cpp
  interaction/testAcousticDamper.cpp LINK msphFoamSolver msphSampling)
add_dependencies(testSolver msphKernels msphCorrections msphTurbulence msphBoundaries msphSampling)
target_compile_definitions(testSolver PRIVATE MSPH_BIN_DIR="${MSPH_PLATFORM_DIR}/bin")
add_dependencies(testSolver blockParticles)
msph_unit_test(testCorrections SOURCES corrections/testCorrections.cpp corrections/testConservation.cpp
  corrections/testShifting.cpp LINK msphInteraction)
add_dependencies(testCorrections msphCorrections)
msph_unit_test(testInteraction SOURCES interaction/testPairsOnce.cpp interaction/testPairDamping.cpp LINK msphInteraction)
msph_unit_test(testTimeSchemes SOURCES timeSchemes/testTimeSchemes.cpp LINK msphTimeSchemes)
msph_unit_test(testVTK SOURCES vtk/testSeries.cpp LINK msphVTK)
