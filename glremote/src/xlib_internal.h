// xlib_internal.h - Xlib's extension interface (close hooks, errors), without the min and
// max macros Xlibint.h defines, which break the C++ standard library.
#pragma once

#include <X11/Xlibint.h>
#undef min
#undef max
