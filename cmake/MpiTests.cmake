# mpi_tests_environment(): every test of the calling directory runs with
# Open MPI's hwloc kept off the X displays.
#
# hwloc's gl plugin (libhwloc-plugins) opens the X displays :0, :1, ... in
# mpirun and in every rank, looking for GPUs. The GLX tests' private Xvfb
# servers take the lowest free display number, so one of them often sits on
# :0; when it stops while a prober holds it, Xlib ends that process with "X
# connection to :0 broken" and the MPI run fails. No test needs hwloc to find
# GPUs through X.
function(mpi_tests_environment)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(tests)
    set_property(TEST ${tests} APPEND PROPERTY ENVIRONMENT "HWLOC_COMPONENTS=-gl")
  endif()
endfunction()
