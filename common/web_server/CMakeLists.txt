# web_server: the HTTP and WebSocket server (Boost.Beast, header-only) of a tool's browser
# page: volren --serve's viewer (and, next, spyglass --ui's debugger).
find_package(Boost 1.74 REQUIRED)
add_library(web_server STATIC web_server.cpp)
set_target_properties(web_server PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(web_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(web_server PUBLIC Boost::headers Threads::Threads)
target_compile_options(web_server PRIVATE ${PROJECT_WARNINGS})
