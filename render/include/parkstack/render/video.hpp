#pragma once
// MP4 video through the ffmpeg binary: raw RGBA frames on a pipe, H.264, yuv420p.
#include <cstdio>
#include <string>

#include "parkstack/render/image.hpp"

namespace parkstack::render {

class VideoWriter {
 public:
  /// Starts ffmpeg; throws std::runtime_error when it is missing or the size is odd.
  VideoWriter(const std::string& file, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame);
  /// Waits for ffmpeg; throws std::runtime_error when it failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::string file_;
  int width_, height_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace parkstack::render
