# libGLEW's exported symbols only grow: glew/abi/libGLEW.symbols is the promise.
# After adding an extension: cmake --build build --target update-abi-list
set(abi_list "${PROJECT_SOURCE_DIR}/glew/abi/libGLEW.symbols")
add_test(NAME abi.symbols_only_grow
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.py
          $<TARGET_FILE:GLEW> ${abi_list} libGLEW.so.2.2)
set_tests_properties(abi.symbols_only_grow PROPERTIES LABELS unit)
# libGLEW is a binary drop-in for GLEW 2.2: every symbol of glew/abi/glew-2.2.symbols
# (made once from Debian's library, never from ours), with its kind and size, and
# Debian's own table where libglew2.2 is installed.
add_test(NAME abi.glew22_superset
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_glew_abi.py
          $<TARGET_FILE:GLEW> ${PROJECT_SOURCE_DIR}/glew/abi/glew-2.2.symbols libGLEW.so.2.2
          /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libGLEW.so.2.2)
set_tests_properties(abi.glew22_superset PROPERTIES LABELS unit)
# One build serves GLX, EGL and OSMesa because libGLEW links none of them:
# its only NEEDED entry is libc (a sanitized build adds the sanitizers' runtimes).
if(NOT PROJECT_SANITIZE)
add_test(NAME abi.needs_only_libc
  COMMAND ${RUN_CHECKED} --regex "^[^\n]*\\(NEEDED\\)[^\n]*\\[libc\\.so\\.6\\]\n$"
          -- sh -c "readelf -d $<TARGET_FILE:GLEW> | grep NEEDED")
set_tests_properties(abi.needs_only_libc PROPERTIES LABELS unit)
endif()
add_custom_target(update-abi-list
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.py
          $<TARGET_FILE:GLEW> ${abi_list} libGLEW.so.2.2 --update
  DEPENDS GLEW)
