#pragma once
// Draws filled triangles in world coordinates into a multisampled (anti-
// aliased) framebuffer of an off-screen GL context, and reads it back.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "parkstack/core/obstacles.hpp"
#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/image.hpp"

namespace parkstack::render {

/// The largest image side (px) a canvas takes: llvmpipe's framebuffer limit.
inline constexpr int kMaxImageSide = 16384;

/// Fits the bounds into the image with a margin, keeping the aspect ratio.
struct Camera {
  Camera(const core::Bounds& world, int width_px, int height_px, double margin_px = 40.0);
  /// The same fit into the pixel rectangle [x0, x0 + width) x [y0, y0 + height) of a larger image (an inset).
  static Camera in_rect(const core::Bounds& world, int x0, int y0, int width_px, int height_px, double margin_px);
  /// Pixel coordinates back to the world.
  Eigen::Vector2d to_world(const Eigen::Vector2d& pixel) const;
  /// World point to pixel coordinates (x right, y down, pixel centres at +0.5).
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& world) const;
  double pixels_per_metre() const { return scale; }

  int width, height;
  double scale;
  Eigen::Vector2d world_center, pixel_center;
};

class Canvas {
 public:
  Canvas(GlContext& context, int width, int height, int samples = 4);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void clear(const Rgba& colour);
  /// Keeps what is drawn so far (every sample); restore_background() puts it back
  /// instead of clearing and drawing it again, as each frame of a video over one plan does.
  void save_background();
  void restore_background();
  /// Later draws touch only [x0, x1) x [y0, y1) (pixels, y down), until unclip().
  void clip(int x0, int y0, int x1, int y1);
  void unclip();
  /// Flat triangles (3 vertices each) in world coordinates, seen through the camera.
  void triangles(const Camera& camera, const std::vector<Eigen::Vector2d>& vertices, const Rgba& colour);
  Image read();
  /// The same into `out`, reusing its storage (a video's frames then cost no allocation).
  void read_into(Image& out);

 private:
  void copy_samples(unsigned from_framebuffer, unsigned to_framebuffer);
  struct Gl;
  std::unique_ptr<Gl> gl_;
  int width_, height_;
};

}  // namespace parkstack::render
