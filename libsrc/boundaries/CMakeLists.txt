msph_library(msphBoundaries SOURCES BoundaryModels.cpp LINK msphParticles OpenMP::OpenMP_CXX)
