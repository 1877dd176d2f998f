// OSMesa backend of GlContext. Only libOSMesa is linked: also linking libGL/libOpenGL binds the
// gl* symbols to GLVND's dispatcher, and then glGetString returns NULL (docs/rendering.md).

#include <GL/osmesa.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/gl_context.h"

namespace asr::sim {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0) {
      throw std::invalid_argument("makeOsMesaContext: invalid size " + std::to_string(width) +
                                  " x " + std::to_string(height));
    }
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error(
          "makeOsMesaContext: OSMesaCreateContextAttribs could not create an OpenGL 3.3 core "
          "profile context");
    }
    buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    try {
      makeCurrent();
      version_ = glString(GL_VERSION, "GL_VERSION");
      renderer_ = glString(GL_RENDERER, "GL_RENDERER");
      int major = 0;
      int minor = 0;
      if (std::sscanf(version_.c_str(), "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33) {
        throw std::runtime_error("makeOsMesaContext: need OpenGL 3.3 core, the driver reports \"" +
                                 version_ + "\" (renderer \"" + renderer_ + "\")");
      }
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }

  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == context_) {
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }
    OSMesaDestroyContext(context_);
  }

  void makeCurrent() override {
    if (OSMesaGetCurrentContext() == context_) {
      return;
    }
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + " x " +
                               std::to_string(height_) + " buffer");
    }
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  const std::string& versionString() const override { return version_; }
  const std::string& rendererString() const override { return renderer_; }

 private:
  static std::string glString(GLenum name, const char* label) {
    const GLubyte* value = glGetString(name);
    if (value == nullptr) {
      throw std::runtime_error(std::string("makeOsMesaContext: glGetString(") + label +
                               ") returned NULL; is libGL or libOpenGL linked besides libOSMesa?");
    }
    return reinterpret_cast<const char*>(value);
  }

  int width_;
  int height_;
  std::vector<unsigned char> buffer_;  // the default framebuffer's colour, owned here
  OSMesaContext context_ = nullptr;
  std::string version_;
  std::string renderer_;
};

}  // namespace

std::unique_ptr<GlContext> makeOsMesaContext(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace asr::sim
