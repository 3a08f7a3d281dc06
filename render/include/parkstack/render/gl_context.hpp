#pragma once
// An off-screen OpenGL context, no window and no display: OSMesa (the
// default) or EGL surfaceless (Mesa 25.1 dropped OSMesa). Chosen at run time.
#include <memory>
#include <optional>
#include <string>

namespace parkstack::render {

enum class Backend { osmesa, egl };

std::optional<Backend> parse_backend(const std::string& name);
const char* to_string(Backend backend);

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Looks up a GL entry point of this context (never the process's libGL).
  virtual void* proc_address(const char* name) const = 0;
  /// The GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string renderer() const = 0;
};

/// Creates and makes current a context; throws std::runtime_error with the reason on failure.
std::unique_ptr<GlContext> create_context(Backend backend);

}  // namespace parkstack::render
