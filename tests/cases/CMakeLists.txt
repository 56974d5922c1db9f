# Case tests: tutorials run (small where their full run is long) through the
# installed applications, exactly as a user runs them.
get_filename_component(msph_options ${MSPH_PLATFORM_DIR} NAME)  # the scripts' etc/bashrc picks this build
set(msph_case_env
  "MSPH_PROJECT_DIR=${CMAKE_SOURCE_DIR}"
  "MSPH_OPTIONS=${msph_options}"
  "MSPH_PLATFORM_DIR=${MSPH_PLATFORM_DIR}")

function(msph_case_test name script)
  cmake_parse_arguments(ARG "" "LABEL" "ARGS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL case)
  endif()
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${msph_case_env}" LABELS ${ARG_LABEL} TIMEOUT 1800)
endfunction()

foreach(method SPH SPH-T mSPH-T mSPH-T-K)
  msph_case_test(case.damBreak2D.${method} damBreak2D.sh ARGS ${method})
endforeach()
msph_case_test(case.badInput badInput.sh)
msph_case_test(case.probes probes.sh)
msph_case_test(case.compareExperiment compareExperiment.sh)
msph_case_test(case.fluidVolume fluidVolume.sh)
msph_case_test(case.lobovsky2D lobovsky2D.sh)
msph_case_test(case.kleefsman3D kleefsman3D.sh)
msph_case_test(case.escape escape.sh)
foreach(method SPH SPH-T mSPH-T mSPH-T-K)
  msph_case_test(case.damBreakWall2D.${method} damBreakWall2D.sh ARGS ${method})
endforeach()
msph_case_test(case.damBreak2D.mSPH-T-K.unstableSettings consistentUnstable.sh)
msph_case_test(case.signals signals.sh)
msph_case_test(case.killRestart killRestart.sh)
msph_case_test(case.paraview paraview.sh)   # skipped without ParaView (Debian's paraview, python3-paraview)
set_tests_properties(case.paraview PROPERTIES SKIP_RETURN_CODE 77)

# Stability stress tests of the four methods (tests/cases/stress.py): a short
# version of each in the default suite, the full ones behind the label
# 'stress' (./Alltest -stress, about 30 minutes on 2 cores).
foreach(test stillWater3D violentImpact stabilityMap)
  add_test(NAME case.stress.${test}.short COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stress.py ${test} --short)
  set_tests_properties(case.stress.${test}.short PROPERTIES ENVIRONMENT "${msph_case_env}" LABELS case TIMEOUT 1800)
  add_test(NAME stress.${test}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stress.py ${test} --out ${CMAKE_BINARY_DIR}/stress/${test})
  set_tests_properties(stress.${test} PROPERTIES ENVIRONMENT "${msph_case_env}" LABELS stress TIMEOUT 7200)
endforeach()

# Long validation runs (./Alltest -validation): the method comparison behind
# the README's tables, about 6 minutes on 2 cores.
add_test(NAME validation.damBreak2D.compareMethods
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tutorials/damBreak2D/compareMethods --out ${CMAKE_BINARY_DIR}/validation/damBreak2D)
set_tests_properties(validation.damBreak2D.compareMethods PROPERTIES ENVIRONMENT "${msph_case_env}" LABELS validation TIMEOUT 3600)
# The paper's Fig. 5 (Hu & Kashiwagi, point A): four methods at dx = 10, 5,
# 2.5 mm, about 36 minutes on 2 cores.
# The Kleefsman tutorial's whole run (6 s of flow; about 7 minutes on 2 cores) and its comparison.
msph_case_test(validation.kleefsman3D kleefsman3D.sh LABEL validation ARGS full ${CMAKE_BINARY_DIR}/validation/kleefsman3D)
add_test(NAME validation.damBreakWall2D.compareMethods
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tutorials/damBreakWall2D/compareMethods --out ${CMAKE_BINARY_DIR}/validation/damBreakWall2D)
set_tests_properties(validation.damBreakWall2D.compareMethods PROPERTIES ENVIRONMENT "${msph_case_env}" LABELS validation TIMEOUT 5400)
