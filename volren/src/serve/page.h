// page.h - the viewer's one page (page.html, embedded at build time).
#pragma once

#include <string_view>

namespace volren {

std::string_view viewer_page();

}  // namespace volren
