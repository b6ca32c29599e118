# cmake --install works, and a project finds the result with
# find_package(GLEW CONFIG) and with pkg-config.
add_test(NAME consumer.installed_tree
  COMMAND ${RUN_CHECKED} --regex "consumer: GLEW 2.2.0, GL 3.3 yes.*consumer: GLEW 2.2.0, GL 3.3 yes"
          -- ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(consumer.installed_tree PROPERTIES LABELS unit)
