msph_library(msphSampling SOURCES SurgeFront.cpp SampleFile.cpp Probes.cpp Gauges.cpp HydrostaticDeviation.cpp EnergyBudget.cpp LINK msphParticles)
