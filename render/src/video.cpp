#include "parkstack/render/video.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>

#include "parkstack/core/error.hpp"
#include "parkstack/core/shell.hpp"

namespace parkstack::render {

VideoWriter::VideoWriter(const std::string& file, int width, int height, double fps)
    : file_(file), width_(width), height_(height) {
  if (width % 2 || height % 2) throw core::InputError(file, "--width/--height", "yuv420p video needs an even width and height");
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0)
    throw core::EnvironmentError(file + ": the ffmpeg binary is not installed (scripts/install-deps installs it)");
  const std::string cmd = "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s " + std::to_string(width) + "x" +
                          std::to_string(height) + " -r " + std::to_string(fps) +
                          " -i - -c:v libx264 -preset veryfast -pix_fmt yuv420p -movflags +faststart " + core::shell_quoted(file);
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw core::EnvironmentError(file + ": cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void VideoWriter::write(const Image& frame) {
  if (!pipe_ || frame.width != width_ || frame.height != height_)
    throw std::logic_error(file_ + ": frame of the wrong size");
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
    throw core::EnvironmentError(file_ + ": ffmpeg stopped reading frames");
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw core::EnvironmentError(file_ + ": ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
}

}  // namespace parkstack::render
