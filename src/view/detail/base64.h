// Standard base64 (RFC 4648 section 4, with '=' padding), for the data embedded in the viewer page.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace dancecut::detail {

// Encodes `bytes` as base64 text.
std::string base64_encode(std::string_view bytes);

}  // namespace dancecut::detail
