// Rhythm estimation entry points (include/dancecut/tempo/rhythm.h). Provisional: being written.
#include "dancecut/tempo/rhythm.h"

namespace dancecut {

result<rhythm_estimate> estimate_rhythm(const motion&, const rhythm_options&) {
  return make_error(error_code::internal, "estimate_rhythm: not implemented yet");
}
result<rhythm_estimate> estimate_rhythm_from_audio(const std::filesystem::path&, const rhythm_options&) {
  return make_error(error_code::internal, "estimate_rhythm_from_audio: not implemented yet");
}
result<rhythm_estimate> estimate_rhythm_combined(const motion&, const std::filesystem::path&, const rhythm_options&) {
  return make_error(error_code::internal, "estimate_rhythm_combined: not implemented yet");
}

}  // namespace dancecut
