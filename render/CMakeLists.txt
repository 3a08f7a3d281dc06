find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

parkstack_module(render
  SOURCES src/gl_context.cpp src/canvas.cpp src/image.cpp src/png.cpp src/shapes.cpp src/scene.cpp src/framing.cpp src/world_layers.cpp src/overlay_draw.cpp src/text.cpp src/video.cpp
  PUBLIC_DEPS parkstack::core
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::EGL PNG::PNG Freetype::Freetype)
