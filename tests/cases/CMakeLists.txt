# Case tests: tutorials run (small where their full run is long) through the
# installed applications, exactly as a user runs them.
set(msph_case_env
  "MSPH_PROJECT_DIR=${CMAKE_SOURCE_DIR}"
  "MSPH_PLATFORM_DIR=${MSPH_PLATFORM_DIR}")

function(msph_case_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${msph_case_env}" LABELS case TIMEOUT 900)
endfunction()

msph_case_test(case.damBreak2D.SPH damBreak2D.sh SPH)
msph_case_test(case.badInput badInput.sh)
