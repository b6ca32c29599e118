# web_server: the HTTP and WebSocket server (Boost.Beast, header-only) of a tool's browser
# page: volren --serve's viewer and spyglass --ui's debugger.
find_package(Boost 1.74 REQUIRED)
add_library(web_server STATIC web_server.cpp)
# web_server_preloadable: for a library loaded into programs built without ASan (spyglass's
# UI library), so never ASan-instrumented. Only an ASan build needs a second compile (it takes
# about a minute); otherwise the two are one.
if(PROJECT_SANITIZE MATCHES "address")
  add_library(web_server_preloadable STATIC web_server.cpp)
  preloaded_library_sanitizers(web_server_preloadable)
  set(web_server_targets web_server web_server_preloadable)
else()
  add_library(web_server_preloadable ALIAS web_server)
  set(web_server_targets web_server)
endif()
foreach(target IN LISTS web_server_targets)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC Boost::headers Threads::Threads)
  target_compile_options(${target} PRIVATE ${PROJECT_WARNINGS})
endforeach()
