# Tests of the loader: real contexts, header coexistence, the exported ABI and
# an installed consumer project. Labels: unit, golden, mpi, bench-smoke.
find_package(GTest REQUIRED)
include(GoogleTest)

# GLX tests run against an Xvfb server that this fixture starts and stops.
set(TEST_X_DISPLAY ":93" CACHE STRING "X display the GLX tests start Xvfb on")
add_test(NAME xvfb.start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh start ${TEST_X_DISPLAY})
add_test(NAME xvfb.stop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh stop ${TEST_X_DISPLAY})
set_tests_properties(xvfb.start PROPERTIES FIXTURES_SETUP xvfb LABELS unit)
set_tests_properties(xvfb.stop PROPERTIES FIXTURES_CLEANUP xvfb LABELS unit)

add_executable(loader_context_test loader/loader_context_test.cpp)
target_link_libraries(loader_context_test PRIVATE GLEW_static glcontext GTest::gtest_main ${CMAKE_DL_LIBS})
target_include_directories(loader_context_test PRIVATE ${PROJECT_SOURCE_DIR}/glew/src)
target_compile_options(loader_context_test PRIVATE ${PROJECT_WARNINGS})
gtest_discover_tests(loader_context_test TEST_PREFIX "loader." NO_PRETTY_VALUES
  PROPERTIES LABELS unit ENVIRONMENT "DISPLAY=${TEST_X_DISPLAY}" FIXTURES_REQUIRED xvfb)

add_subdirectory(headers)
add_subdirectory(abi)
add_subdirectory(consumer)
