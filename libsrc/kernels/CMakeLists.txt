msph_library(msphKernels SOURCES Kernels.cpp LINK msphParticles)
