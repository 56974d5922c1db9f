add_subdirectory(solvers/msphFoam)
add_subdirectory(utilities/blockParticles)
add_subdirectory(utilities/msphToVTK)
add_subdirectory(utilities/probeSample)
