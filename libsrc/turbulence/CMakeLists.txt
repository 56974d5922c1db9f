# The viscosity models (artificial, laminar, laminar + SPS): their coefficients
# here, their pair terms inline in the headers for the interaction passes.
msph_library(msphTurbulence SOURCES Viscosity.cpp LINK msphParticles)
