// OpenGL 3.3 core through OSMesa. The gl* entry points are exported by libOSMesa itself, so the
// prototypes are linked directly; no loader and no libGL (docs/rendering.md).
#define GL_GLEXT_PROTOTYPES
#include "sim/render/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim/render/shaders.h"

namespace asr::sim {
namespace {

// Fixed sun direction in the world (towards the light): high, from +x/+y, so box faces differ.
const Eigen::Vector3f kLightDirW = Eigen::Vector3f(0.4f, 0.3f, 1.0f).normalized();

GLint uniform(GLuint program, const char* name) {
  const GLint location = glGetUniformLocation(program, name);
  if (location < 0) {
    throw std::logic_error(std::string("Renderer: shader has no uniform ") + name);
  }
  return location;
}

void setColor(GLuint program, const Rgba& c) {
  glUniform4f(uniform(program, "uColor"), c.r, c.g, c.b, c.a);
}

void setCamera(GLuint program, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
  // Eigen is column-major like GL, so no transpose.
  glUniformMatrix4fv(uniform(program, "uView"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(uniform(program, "uProjection"), 1, GL_FALSE, projection.data());
}

// Per instance: model matrix (16 floats, column-major), normal matrix (9), colour (4).
constexpr int kInstanceFloats = 29;

void appendInstance(const MeshInstance& instance, std::vector<float>& data) {
  Eigen::Matrix4d model = instance.X_WO.matrix();
  model.block<3, 3>(0, 0) = instance.X_WO.linear() * instance.scale.asDiagonal();
  const Eigen::Matrix4f m = model.cast<float>();
  const Eigen::Matrix3f normal = m.block<3, 3>(0, 0).inverse().transpose();
  data.insert(data.end(), m.data(), m.data() + 16);
  data.insert(data.end(), normal.data(), normal.data() + 9);
  const Rgba& c = instance.color;
  data.insert(data.end(), {c.r, c.g, c.b, c.a});
}

void checkGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", error);
    throw std::runtime_error(std::string("Renderer: GL error ") + code + " in " + what);
  }
}

}  // namespace

Renderer::Renderer(int width, int height, int msaa_samples)
    : width_(width), height_(height), context_(makeOsMesaContext(width, height)) {
  mesh_program_ = buildProgram(kMeshShader, "mesh");
  flat_program_ = buildProgram(kFlatShader, "flat");
  line_program_ = buildProgram(kLineShader, "line");
  instanced_program_ = buildProgram(kInstancedMeshShader, "instanced mesh");
  glGenBuffers(1, &instance_buffer_);

  glGenVertexArrays(1, &dynamic_vertex_array_);
  glGenBuffers(1, &dynamic_buffer_);
  glBindVertexArray(dynamic_vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, dynamic_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  glBindVertexArray(0);

  createFramebuffer(msaa_samples);
  glViewport(0, 0, width_, height_);
  glDisable(GL_CULL_FACE);  // meshes may be open
  glDepthFunc(GL_LESS);
  // "Over" for colour and alpha, so the image alpha stays 1 over an opaque background.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  checkGl("Renderer setup");
}

void Renderer::createFramebuffer(int requested_samples) {
  msaa_samples_ = 1;
  if (requested_samples <= 1) {
    return;
  }
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::min(requested_samples, static_cast<int>(max_samples));
  if (samples <= 1) {
    return;
  }
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(2, renderbuffers_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            renderbuffers_[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            renderbuffers_[1]);
  GLint actual = 0;
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE && actual > 1) {
    msaa_samples_ = actual;
    return;
  }
  // Incomplete: draw into the context's own single-sampled buffer; msaaSamples() reports 1.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(2, renderbuffers_);
  glDeleteFramebuffers(1, &framebuffer_);
  renderbuffers_[0] = renderbuffers_[1] = 0;
  framebuffer_ = 0;
  glGetError();  // the failed allocation's error is reported through msaaSamples() instead
}

Renderer::~Renderer() {
  context_->makeCurrent();
  for (GpuMesh& mesh : meshes_) {
    glDeleteVertexArrays(1, &mesh.vertex_array);
    glDeleteBuffers(4, mesh.buffers);
  }
  glDeleteVertexArrays(1, &dynamic_vertex_array_);
  glDeleteBuffers(1, &dynamic_buffer_);
  glDeleteBuffers(1, &instance_buffer_);
  glDeleteProgram(instanced_program_);
  glDeleteProgram(mesh_program_);
  glDeleteProgram(flat_program_);
  glDeleteProgram(line_program_);
  if (framebuffer_ != 0) {
    glDeleteRenderbuffers(2, renderbuffers_);
    glDeleteFramebuffers(1, &framebuffer_);
  }
}

MeshId Renderer::upload(const TriangleMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
    throw std::invalid_argument("Renderer::upload: " + std::to_string(mesh.indices.size()) +
                                " indices is not a positive multiple of 3");
  }
  if (mesh.normals.size() != n) {
    throw std::invalid_argument("Renderer::upload: " + std::to_string(mesh.normals.size()) +
                                " normals for " + std::to_string(n) + " positions");
  }
  if (!mesh.colors.empty() && mesh.colors.size() != n) {
    throw std::invalid_argument("Renderer::upload: " + std::to_string(mesh.colors.size()) +
                                " colours for " + std::to_string(n) + " positions");
  }
  const auto max_index = *std::max_element(mesh.indices.begin(), mesh.indices.end());
  if (max_index >= n) {
    throw std::invalid_argument("Renderer::upload: index " + std::to_string(max_index) +
                                " out of range for " + std::to_string(n) + " positions");
  }
  context_->makeCurrent();
  GpuMesh gpu;
  gpu.index_count = static_cast<int>(mesh.indices.size());
  glGenVertexArrays(1, &gpu.vertex_array);
  glGenBuffers(mesh.colors.empty() ? 3 : 4, gpu.buffers);
  if (mesh.colors.empty()) {
    std::swap(gpu.buffers[2], gpu.buffers[3]);  // keep the index buffer at [3]
  }
  glBindVertexArray(gpu.vertex_array);
  const auto attribute = [](GLuint buffer, GLuint location, GLint size, std::size_t bytes,
                            const void* data) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  // Eigen's fixed-size float vectors are tightly packed, so the vectors upload as they are.
  attribute(gpu.buffers[0], 0, 3, n * sizeof(Eigen::Vector3f), mesh.positions.data());
  attribute(gpu.buffers[1], 1, 3, n * sizeof(Eigen::Vector3f), mesh.normals.data());
  if (!mesh.colors.empty()) {
    attribute(gpu.buffers[2], 2, 4, n * sizeof(Eigen::Vector4f), mesh.colors.data());
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.buffers[3]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  checkGl("Renderer::upload");
  meshes_.push_back(gpu);
  return static_cast<MeshId>(meshes_.size() - 1);
}

void Renderer::requireFrame(const char* what) const {
  if (!in_frame_) {
    throw std::logic_error(std::string("Renderer::") + what +
                           " called outside beginFrame/endFrame");
  }
}

void Renderer::beginFrame(const RenderCamera& camera, const Rgba& background) {
  beginFrame(camera, background, width_, height_);
}

void Renderer::beginFrame(const RenderCamera& camera, const Rgba& background, int frame_width,
                          int frame_height, Antialiasing antialiasing) {
  if (frame_width < 1 || frame_height < 1 || frame_width > width_ || frame_height > height_) {
    throw std::invalid_argument("Renderer::beginFrame: frame " + std::to_string(frame_width) +
                                " x " + std::to_string(frame_height) + " outside 1 x 1 .. " +
                                std::to_string(width_) + " x " + std::to_string(height_));
  }
  if (in_frame_) {
    throw std::logic_error("Renderer::beginFrame called twice without endFrame");
  }
  context_->makeCurrent();
  in_frame_ = true;
  frame_width_ = frame_width;
  frame_height_ = frame_height;
  view_ = camera.viewMatrix();
  projection_ = camera.projectionMatrix();
  orthographic_ = camera.isOrthographic();
  deferred_.clear();
  frame_target_ = antialiasing == Antialiasing::Msaa ? framebuffer_ : 0;
  glBindFramebuffer(GL_FRAMEBUFFER, frame_target_);
  glViewport(0, 0, frame_width_, frame_height_);
  glDepthMask(GL_TRUE);
  glClearColor(background.r, background.g, background.b, background.a);
  // Only the frame's corner: clearing the whole buffer would cost as much as a full frame.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, frame_width_, frame_height_);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
}

void Renderer::drawMesh(MeshId mesh, const Pose3& X_WO, const Rgba& color,
                        const Eigen::Vector3d& scale, Shading shading) {
  requireFrame("drawMesh");
  requireMesh(mesh, "drawMesh");
  if (!(scale.minCoeff() > 0.0)) {
    throw std::invalid_argument("Renderer::drawMesh: scale must be positive");
  }
  Eigen::Matrix4d model = X_WO.matrix();
  model.block<3, 3>(0, 0) = X_WO.linear() * scale.asDiagonal();
  if (color.a < 1.0f) {
    deferred_.push_back(
        {Primitive::kMesh, mesh, model.cast<float>(), color, {}, 0.0f, {}, shading});
    return;
  }
  submitMesh(mesh, model.cast<float>(), color, shading);
}

void Renderer::requireMesh(MeshId mesh, const char* what) const {
  if (mesh >= meshes_.size()) {
    throw std::out_of_range(std::string("Renderer::") + what + ": unknown mesh id " +
                            std::to_string(mesh));
  }
}

void Renderer::drawMeshInstances(MeshId mesh, const std::vector<MeshInstance>& instances) {
  requireFrame("drawMeshInstances");
  requireMesh(mesh, "drawMeshInstances");
  std::vector<float> opaque, translucent;
  for (const MeshInstance& instance : instances) {
    if (!(instance.scale.minCoeff() > 0.0)) {
      throw std::invalid_argument("Renderer::drawMeshInstances: scale must be positive");
    }
    appendInstance(instance, instance.color.a < 1.0f ? translucent : opaque);
  }
  if (!translucent.empty()) {
    deferred_.push_back({Primitive::kMeshInstances,
                         mesh,
                         Eigen::Matrix4f::Identity(),
                         Rgba{},
                         {},
                         0.0f,
                         std::move(translucent)});
  }
  submitInstances(mesh, opaque);
}

void Renderer::drawLines(const std::vector<Eigen::Vector3d>& segment_endpoints_W, const Rgba& color,
                         float width_px) {
  requireFrame("drawLines");
  if (segment_endpoints_W.size() % 2 != 0) {
    throw std::invalid_argument("Renderer::drawLines: odd number of endpoints (" +
                                std::to_string(segment_endpoints_W.size()) + ")");
  }
  if (!(width_px > 0.0f)) {
    throw std::invalid_argument("Renderer::drawLines: width must be positive");
  }
  if (color.a < 1.0f) {
    deferred_.push_back({Primitive::kLines,
                         0,
                         Eigen::Matrix4f::Identity(),
                         color,
                         toFloat(segment_endpoints_W),
                         width_px,
                         {}});
    return;
  }
  submitDynamic(Primitive::kLines, toFloat(segment_endpoints_W), color, width_px);
}

void Renderer::drawTriangles(const std::vector<Eigen::Vector3d>& tri_vertices_W,
                             const Rgba& color) {
  requireFrame("drawTriangles");
  if (tri_vertices_W.size() % 3 != 0) {
    throw std::invalid_argument(
        "Renderer::drawTriangles: " + std::to_string(tri_vertices_W.size()) +
        " vertices is not a multiple of 3");
  }
  if (color.a < 1.0f) {
    deferred_.push_back({Primitive::kTriangles,
                         0,
                         Eigen::Matrix4f::Identity(),
                         color,
                         toFloat(tri_vertices_W),
                         0.0f,
                         {}});
    return;
  }
  submitDynamic(Primitive::kTriangles, toFloat(tri_vertices_W), color, 0.0f);
}

std::vector<Eigen::Vector3f> Renderer::toFloat(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3f> result;
  result.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    result.push_back(p.cast<float>());
  }
  return result;
}

void Renderer::submitMesh(MeshId mesh, const Eigen::Matrix4f& model, const Rgba& color,
                          Shading shading) {
  const Eigen::Matrix3f normal_matrix = model.block<3, 3>(0, 0).inverse().transpose();
  glUseProgram(mesh_program_);
  setCamera(mesh_program_, view_, projection_);
  glUniformMatrix4fv(uniform(mesh_program_, "uModel"), 1, GL_FALSE, model.data());
  glUniformMatrix3fv(uniform(mesh_program_, "uNormalMatrix"), 1, GL_FALSE, normal_matrix.data());
  glUniform3fv(uniform(mesh_program_, "uLightDirW"), 1, kLightDirW.data());
  glUniform1i(uniform(mesh_program_, "uOrthographic"), orthographic_ ? 1 : 0);
  glUniform1i(uniform(mesh_program_, "uUnlit"), shading == Shading::Unlit ? 1 : 0);
  setColor(mesh_program_, color);
  // Meshes without a colour buffer read attribute 2's constant value: white.
  glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  const GpuMesh& gpu = meshes_[mesh];
  glBindVertexArray(gpu.vertex_array);
  glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void Renderer::submitInstances(MeshId mesh, const std::vector<float>& instance_data) {
  if (instance_data.empty()) {
    return;
  }
  glUseProgram(instanced_program_);
  setCamera(instanced_program_, view_, projection_);
  glUniform3fv(uniform(instanced_program_, "uLightDirW"), 1, kLightDirW.data());
  glUniform1i(uniform(instanced_program_, "uOrthographic"), orthographic_ ? 1 : 0);
  glUniform1i(uniform(instanced_program_, "uUnlit"), 0);
  setColor(instanced_program_, Rgba{1.0f, 1.0f, 1.0f, 1.0f});
  glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  const GpuMesh& gpu = meshes_[mesh];
  glBindVertexArray(gpu.vertex_array);
  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instance_data.size() * sizeof(float)),
               instance_data.data(), GL_STREAM_DRAW);
  // Attributes 3..10 of the mesh's vertex array read the instance buffer, one step per instance;
  // they are switched off again below so plain draws of this mesh never see them.
  constexpr GLsizei stride = kInstanceFloats * sizeof(float);
  const auto attribute = [&](GLuint location, GLint size, int first_float) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(first_float * sizeof(float)));
    glVertexAttribDivisor(location, 1);
  };
  for (int column = 0; column < 4; ++column) attribute(3 + column, 4, 4 * column);
  for (int column = 0; column < 3; ++column) attribute(7 + column, 3, 16 + 3 * column);
  attribute(10, 4, 25);
  glDrawElementsInstanced(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr,
                          static_cast<GLsizei>(instance_data.size() / kInstanceFloats));
  for (GLuint location = 3; location <= 10; ++location) glDisableVertexAttribArray(location);
  glBindVertexArray(0);
}

void Renderer::submitDynamic(Primitive primitive, const std::vector<Eigen::Vector3f>& vertices_W,
                             const Rgba& color, float width_px) {
  if (vertices_W.empty()) {
    return;
  }
  const GLuint program = primitive == Primitive::kLines ? line_program_ : flat_program_;
  glUseProgram(program);
  setCamera(program, view_, projection_);
  setColor(program, color);
  if (primitive == Primitive::kLines) {
    glUniform2f(uniform(program, "uViewportPx"), static_cast<float>(frame_width_),
                static_cast<float>(frame_height_));
    glUniform1f(uniform(program, "uWidthPx"), width_px);
  }
  glBindVertexArray(dynamic_vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, dynamic_buffer_);
  // Dynamic geometry is small (frusta, paths); a fresh store per draw avoids GPU stalls.
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(vertices_W.size() * sizeof(Eigen::Vector3f)),
               vertices_W.data(), GL_STREAM_DRAW);
  glDrawArrays(primitive == Primitive::kLines ? GL_LINES : GL_TRIANGLES, 0,
               static_cast<GLsizei>(vertices_W.size()));
  glBindVertexArray(0);
}

Image Renderer::endFrame() {
  requireFrame("endFrame");
  in_frame_ = false;
  context_->makeCurrent();
  if (!deferred_.empty()) {
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    for (const DeferredDraw& draw : deferred_) {
      if (draw.primitive == Primitive::kMesh) {
        submitMesh(draw.mesh, draw.model, draw.color, draw.shading);
      } else if (draw.primitive == Primitive::kMeshInstances) {
        submitInstances(draw.mesh, draw.instance_data);
      } else {
        submitDynamic(draw.primitive, draw.vertices_W, draw.color, draw.width_px);
      }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    deferred_.clear();
  }
  if (frame_target_ != 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, frame_target_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, frame_width_, frame_height_, 0, 0, frame_width_, frame_height_,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  Image image(frame_width_, frame_height_);
  glReadPixels(0, 0, frame_width_, frame_height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  checkGl("Renderer::endFrame");

  // GL's row 0 is the bottom; Image's is the top. Flipped in place: a second full-size buffer
  // costs more in fresh-page faults than the copy itself.
  const std::size_t row_bytes = static_cast<std::size_t>(frame_width_) * 4;
  for (int top = 0, bottom = frame_height_ - 1; top < bottom; ++top, --bottom) {
    const auto top_row = image.rgba.begin() + static_cast<std::ptrdiff_t>(top * row_bytes);
    std::swap_ranges(top_row, top_row + static_cast<std::ptrdiff_t>(row_bytes),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>(bottom * row_bytes));
  }
  return image;
}

}  // namespace asr::sim
