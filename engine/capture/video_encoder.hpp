// MP4/H.264 writer on the FFmpeg libraries (libavformat, libavcodec/libx264, libswscale).
// Frames stream in one at a time (RGBA, top-down) and are converted to yuv420p (BT.709, limited
// range). The file is fragmented MP4 (movflags frag_keyframe+empty_moov+default_base_moof, a
// keyframe every second), so a render that dies half way still leaves a playable file with every
// fragment written so far; finish() flushes the encoder and writes the trailer.
#pragma once

#include <memory>
#include <string>

#include "render/image.hpp"

namespace bs::capture {

struct VideoSettings {
  int width = 1280, height = 720;  // must be even (yuv420p)
  double fps = 30;
  std::string preset = "veryfast";
  int crf = 20;
  int threads = 0;  // 0 = libx264's choice
};

class VideoEncoder {
 public:
  // Throws InputError naming the file for odd sizes or when the file cannot be opened.
  VideoEncoder(const std::string& path, const VideoSettings& s);
  ~VideoEncoder();  // finishes the file if finish() was not called
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const render::Image& frame);  // frame size must match
  void finish();
  long frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace bs::capture
