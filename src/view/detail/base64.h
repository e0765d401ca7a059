// Standard base64 (RFC 4648 section 4, with '=' padding), for the data embedded in the viewer page.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace dancecut::detail {

// Encodes `bytes` as base64 text.
std::string base64_encode(std::string_view bytes);
// Decodes base64 text; characters outside the alphabet (and the padding) are skipped. For tests
// and tools reading a page back.
std::string base64_decode(std::string_view text);

}  // namespace dancecut::detail
