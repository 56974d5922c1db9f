msph_library(msphSampling SOURCES SurgeFront.cpp LINK msphParticles)
