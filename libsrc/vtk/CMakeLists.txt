msph_library(msphVTK SOURCES VtuWriter.cpp LINK msphCore VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
