# cmake --install works, and a project finds the result with
# find_package(GLEW CONFIG) and with pkg-config.
add_test(NAME consumer.installed_tree
  COMMAND ${RUN_CHECKED} --regex "consumer: installed libGLEW.so.2.2.0, SONAME libGLEW.so.2.2, libGLEW.so.2 -> libGLEW.so.2.2\nconsumer: GLEW 2.2.0, GL 3.3 yes.*consumer: GLEW 2.2.0, GL 3.3 yes"
          -- ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(consumer.installed_tree PROPERTIES LABELS unit)

# cpack's Debian package stands in for libglew2.2 (Provides, Replaces,
# Conflicts), and holds our libGLEW.so.2.2 alone, with GLEW 2.2's ABI. Made from
# a tree configured for /usr and inspected with dpkg-deb: never installed here.
# Not in the sanitized pass: the package's build is the plain one.
find_program(DPKG_DEB dpkg-deb)
if(DPKG_DEB AND NOT PROJECT_SANITIZE)
  add_test(NAME consumer.debian_package
    COMMAND ${RUN_CHECKED} --regex "package: fields and files as a stand-in for libglew2.2 needs"
            -- ${CMAKE_CURRENT_SOURCE_DIR}/package.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package
            ${PROJECT_SOURCE_DIR}/tests/abi/check_glew_abi.py ${PROJECT_SOURCE_DIR}/glew/abi/glew-2.2.symbols)
  set_tests_properties(consumer.debian_package PROPERTIES LABELS unit TIMEOUT 600)
endif()
