msph_library(msphTurbulence SOURCES Turbulence.cpp LINK msphKernels OpenMP::OpenMP_CXX)
