msph_library(msphParticles
  SOURCES SphModels.cpp ParticleIO.cpp ParticleGenerators.cpp PhysicalProperties.cpp CaseSettings.cpp LatticeStability.cpp
  LINK msphCore OpenMP::OpenMP_CXX)
