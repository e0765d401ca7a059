// The viewer's bundled HTML template (generated at build time by cmake/viewer.cmake from viewer/).
#pragma once

#include <string_view>

namespace dancecut::detail {

// The page template with its markers __DANCECUT_TITLE__ and __DANCECUT_DATA__, or empty when the
// library was built without the bundled page (viewer/node_modules missing at configure time).
std::string_view viewer_page_template();

}  // namespace dancecut::detail
