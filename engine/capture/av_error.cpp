// FFmpeg error text; see av_error.hpp.
#include "capture/av_error.hpp"

extern "C" {
#include <libavutil/error.h>
}

namespace bs::capture {

std::string av_error(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

}  // namespace bs::capture
