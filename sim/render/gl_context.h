#pragma once
// A headless OpenGL context with its own framebuffer of a fixed size. The interface hides the
// platform (OSMesa today; EGL could be added behind it) from the renderer.

#include <memory>
#include <string>

namespace asr::sim {

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the context to the calling thread (a no-op if it already is). A context is used by one
  // thread at a time; each thread that renders needs its own.
  virtual void makeCurrent() = 0;

  virtual int width() const = 0;
  virtual int height() const = 0;
  // GL_VERSION and GL_RENDERER as read when the context was created.
  virtual const std::string& versionString() const = 0;
  virtual const std::string& rendererString() const = 0;

 protected:
  GlContext() = default;
};

// An OpenGL 3.3 core-profile context on OSMesa (llvmpipe) rendering into a width x height RGBA
// buffer; the context is current on return. Throws std::runtime_error if no such context can be
// made or the driver reports a version below 3.3 (the message carries GL_VERSION). For another
// size, make another context.
std::unique_ptr<GlContext> makeOsMesaContext(int width, int height);

}  // namespace asr::sim
