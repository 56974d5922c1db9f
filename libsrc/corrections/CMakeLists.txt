msph_library(msphCorrections SOURCES DensityFilters.cpp LINK msphKernels OpenMP::OpenMP_CXX)
