add_subdirectory(unit)
add_subdirectory(cases)
if(NOT MSPH_SANITIZE)  # benchmarks time the optimised build only
  add_subdirectory(bench)
endif()
get_filename_component(msph_options_for_fuzz ${MSPH_PLATFORM_DIR} NAME)  # its seeds come from this build's blockParticles
add_subdirectory(fuzz)
