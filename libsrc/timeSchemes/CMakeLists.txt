msph_library(msphTimeSchemes
  SOURCES TimeScheme.cpp PredictorCorrector.cpp VelocityVerlet.cpp RungeKutta4.cpp
  LINK msphInteraction OpenMP::OpenMP_CXX)
