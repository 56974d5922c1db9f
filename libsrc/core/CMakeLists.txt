msph_library(msphCore
  SOURCES Error.cpp Dictionary.cpp Libraries.cpp Time.cpp FieldIO.cpp Application.cpp ThreadTuner.cpp
  LINK Eigen3::Eigen Boost::program_options ${CMAKE_DL_LIBS})
