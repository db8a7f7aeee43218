// Lossless joining of MP4 parts (libavformat remux, no re-encoding): the parts of one render split
// into frame ranges (`buoyscope render --frames A:B`, one process or node each) become one
// fragmented MP4 with the packets of every part in order, timestamps shifted so that each part
// starts where the one before ended. The parts must hold one H.264 video stream each with the
// same size, frame rate and codec header (the same render settings); anything else is refused
// with an InputError naming the part. The output appears only when complete (written to
// OUT.tmp, renamed).
#pragma once

#include <string>
#include <vector>

namespace bs::capture {

struct JoinResult {
  long packets = 0;    // video packets (frames) written
  double seconds = 0;  // duration of the joined video
};

JoinResult join_videos(const std::vector<std::string>& parts, const std::string& out);

}  // namespace bs::capture
