// FFmpeg's text for one of its error codes (av_strerror), for the messages of the video encoder
// and the MP4 join.
#pragma once

#include <string>

namespace bs::capture {

std::string av_error(int err);

}  // namespace bs::capture
