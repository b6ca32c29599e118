# volren's frame rate on the stent beside VTK's mappers, in the same run.
set(VOLREN_STENT "${PROJECT_SOURCE_DIR}/../shared/data/stent.nrrd" CACHE FILEPATH "the stent CT volume")
add_custom_target(bench-volren
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fps.py --volren $<TARGET_FILE:volren>
          --stent ${VOLREN_STENT}
  DEPENDS volren USES_TERMINAL)
add_dependencies(bench bench-volren)
if(BUILD_TESTING)
  add_test(NAME bench.volren_fps
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fps.py --volren $<TARGET_FILE:volren>
            --stent ${VOLREN_STENT} --sizes 64 --frames 2 --no-vtk)
  set_tests_properties(bench.volren_fps PROPERTIES LABELS bench-smoke)
endif()

# The speed-for-accuracy study: CSV and plot in the build tree.
add_custom_target(study
  COMMAND $<TARGET_FILE:volren-study> --stent ${VOLREN_STENT} --csv ${CMAKE_BINARY_DIR}/study.csv
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/study/plot_study.sh ${CMAKE_BINARY_DIR}/study.csv
          ${CMAKE_BINARY_DIR}/study.png
  DEPENDS volren-study USES_TERMINAL)
