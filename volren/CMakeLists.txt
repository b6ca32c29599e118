# volren: the texture-slicing volume renderer. It sees GL only through a
# subset loader generated for GL 3.3 core (our glew), never system GL headers.
# Debian's TeemConfig.cmake points its imported target at the package's
# build directory, so find the header and library directly.
find_path(TEEM_INCLUDE_DIR teem/nrrd.h)
find_library(TEEM_LIBRARY teem)
if(NOT TEEM_INCLUDE_DIR OR NOT TEEM_LIBRARY)
  message(FATAL_ERROR "Teem not found: install the Debian package libteem-dev")
endif()
find_package(PNG REQUIRED)
find_package(BZip2 REQUIRED)  # counts what bzip2 data decodes to before Teem allocates it
find_package(libjpeg-turbo REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)

# LOAD_ALL_GL: the context is OSMesa or EGL, chosen at run time, so even GL
# 1.1 must come from that context, never from a linked libGL.
glgen_add_loader(volren_glew STATIC LOAD_ALL_GL VERSION 3.3 PROFILE core
  EXTENSIONS "GL_KHR_debug GL_ARB_pipeline_statistics_query" OUTPUT_NAME volren_glew)

# Everything without GL or MPI: volume, classification, geometry, partitions, reference.
add_library(volren_core STATIC
  src/core/volume.cpp
  src/core/image.cpp
  src/core/buffer_allocator.cpp
  src/core/bricks.cpp
  src/core/input_file.cpp
  src/core/image_metrics.cpp
  src/core/peak_memory.cpp
  src/io/nrrd_reader.cpp
  src/io/decoded_size.cpp
  src/io/raw_reader.cpp
  src/io/volume_checks.cpp
  src/io/image_writer.cpp
  src/io/output_file.cpp
  src/classify/transfer_function.cpp
  src/classify/opacity.cpp
  src/classify/tables.cpp
  src/scene/synthetic.cpp
  src/scene/analytic.cpp
  src/render/camera.cpp
  src/render/slicing.cpp
  src/render/visibility.cpp
  src/render/empty_space.cpp
  src/parallel/partition.cpp
  src/render/settings.cpp
  src/render/target_error.cpp
  src/render/target_guard.cpp
  src/reference/field_sampler.cpp
  src/reference/ray_caster.cpp
  src/composite/over_kernels.cpp
  src/composite/transport.cpp
  src/composite/layer.cpp
  src/composite/strategies.cpp
)
set_source_files_properties(src/composite/over_kernels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Setup's passes over every voxel (value ranges, empty-space blocks):
# vectorized, which -O2's cheap cost model leaves undone; integer and
# min/max work only, so no result changes.
# (GCC's flags; clang, the fuzz build's compiler, vectorizes these at -O2.)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/core/volume.cpp src/render/empty_space.cpp PROPERTIES COMPILE_OPTIONS "-ftree-vectorize;-fvect-cost-model=dynamic")
endif()
target_include_directories(volren_core PUBLIC src ${TEEM_INCLUDE_DIR})
target_link_libraries(volren_core PUBLIC ${TEEM_LIBRARY} PNG::PNG BZip2::BZip2 libjpeg-turbo::turbojpeg Threads::Threads)
target_compile_options(volren_core PRIVATE ${PROJECT_WARNINGS})

# The GL renderer, through the subset loader and a run-time chosen context.
add_library(volren_gl STATIC
  src/render/gl_context.cpp
  src/render/gl_objects.cpp
  src/render/shaders.cpp
  src/render/slice_renderer.cpp
)
target_link_libraries(volren_gl PUBLIC volren_core volren_glew glcontext ${CMAKE_DL_LIBS})
target_compile_options(volren_gl PRIVATE ${PROJECT_WARNINGS})

# Open MPI for `mpirun -np N volren` (libopenmpi-dev).
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(volren_parallel STATIC
  src/parallel/mpi_transport.cpp
)
target_link_libraries(volren_parallel PUBLIC volren_core MPI::MPI_CXX)
target_compile_options(volren_parallel PRIVATE ${PROJECT_WARNINGS})

# The browser viewer (--serve): Boost.Beast serves the embedded page and the
# frame stream, nlohmann-json reads and writes its messages, libturbojpeg
# encodes the frames.
find_package(Boost 1.74 REQUIRED)
set(viewer_page_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_page.cpp)
add_custom_command(OUTPUT ${viewer_page_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/src/serve/page.html -DOUTPUT=${viewer_page_cpp}
          -DFUNCTION=viewer_page -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS src/serve/page.html ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the viewer page")
add_library(volren_serve STATIC
  src/serve/protocol.cpp
  src/serve/steering.cpp
  ${viewer_page_cpp}
)
target_include_directories(volren_serve PUBLIC src)
target_link_libraries(volren_serve PUBLIC volren_core web_server nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(volren_serve PRIVATE ${PROJECT_WARNINGS})

add_library(volren_app STATIC
  src/app/options.cpp
  src/app/parallel_frames.cpp
  src/app/rank_volume.cpp
  src/app/scene_setup.cpp
  src/app/progress.cpp
  src/app/interrupt.cpp
  src/app/huge_pages.cpp
  src/app/frame_loop.cpp
  src/app/frame_pipeline.cpp
  src/app/study.cpp
  src/app/serve_loop.cpp
)
target_link_libraries(volren_app PUBLIC volren_gl volren_parallel volren_serve CLI11::CLI11)
target_compile_options(volren_app PRIVATE ${PROJECT_WARNINGS})

add_executable(volren src/app/main.cpp)
target_link_libraries(volren PRIVATE volren_app)
target_compile_options(volren PRIVATE ${PROJECT_WARNINGS})

add_executable(volren-study src/app/study_main.cpp)
target_link_libraries(volren-study PRIVATE volren_app)
target_compile_options(volren-study PRIVATE ${PROJECT_WARNINGS})
