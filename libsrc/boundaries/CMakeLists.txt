msph_library(msphBoundaries SOURCES DynamicBoundary.cpp LINK msphParticles)
