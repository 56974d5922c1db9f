msph_library(msphTurbulence SOURCES Passes2D.cpp Passes3D.cpp LINK msphKernels OpenMP::OpenMP_CXX)
