add_executable(msphToVTK msphToVTK.cpp)
target_link_libraries(msphToVTK PRIVATE msphParticles msphVTK)
