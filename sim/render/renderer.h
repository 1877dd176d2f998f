#pragma once
// Headless rasteriser for snapshots and maps: meshes uploaded once, drawn per frame with simple
// lighting, plus lines and transparent triangles (frustum faces), read back as an Image.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/pose.h"
#include "sim/assets/mesh.h"
#include "sim/render/gl_context.h"
#include "sim/render/image.h"
#include "sim/render/render_camera.h"

namespace asr::sim {

using MeshId = std::uint32_t;

// Lit: the lighting of docs/rendering.md. Unlit: the albedo as it is (maps, where a colour must
// match its legend exactly).
enum class Shading { Lit, Unlit };

// Per frame: drawn into the multisampled framebuffer (smooth edges, about four times the
// rasteriser's work on llvmpipe) or straight into the context's single-sampled buffer.
enum class Antialiasing { Msaa, None };

// One copy of a mesh in drawMeshInstances: its pose, per-axis scale (> 0) and colour.
struct MeshInstance {
  Pose3 X_WO = Pose3::Identity();
  Rgba color;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

class Renderer {
 public:
  // Owns an OSMesa context of width x height (current on the calling thread). With
  // msaa_samples > 1 frames are drawn into a multisampled framebuffer and resolved; if the
  // driver rejects that framebuffer the renderer draws without MSAA (see msaaSamples()).
  explicit Renderer(int width, int height, int msaa_samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  double aspect() const { return static_cast<double>(width_) / height_; }
  // Samples per pixel actually in use: 1 without MSAA.
  int msaaSamples() const { return msaa_samples_; }
  const GlContext& context() const { return *context_; }

  // Copies the mesh to GPU buffers once. Per-vertex colours, if present, multiply the colour
  // given to drawMesh. Throws std::invalid_argument for inconsistent meshes.
  MeshId upload(const TriangleMesh& mesh);

  // Starts a frame: clears to `background` and fixes the camera for the draws that follow.
  void beginFrame(const RenderCamera& camera, const Rgba& background);
  // A frame of frame_width x frame_height pixels (each in 1 .. the renderer's size), drawn in a
  // corner of the buffer, so images of several sizes share one context and its uploaded meshes.
  // Throws std::invalid_argument for a size outside that range. Antialiasing::None draws that
  // frame without MSAA even when the renderer has it.
  void beginFrame(const RenderCamera& camera, const Rgba& background, int frame_width,
                  int frame_height, Antialiasing antialiasing = Antialiasing::Msaa);
  // Draws an uploaded mesh at X_WO, scaled per object axis (scale > 0) before posing.
  void drawMesh(MeshId mesh, const Pose3& X_WO, const Rgba& color,
                const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                Shading shading = Shading::Lit);
  // Many copies of one mesh in one instanced draw call (predicted poses: thousands per frame).
  // Looks like one drawMesh per instance; instances with alpha < 1 are deferred like drawMesh.
  void drawMeshInstances(MeshId mesh, const std::vector<MeshInstance>& instances);
  // Unlit segments: endpoints pairwise (0-1, 2-3, ...), width in pixels.
  void drawLines(const std::vector<Eigen::Vector3d>& segment_endpoints_W, const Rgba& color,
                 float width_px = 1.0f);
  // Unlit triangles: vertices in threes.
  void drawTriangles(const std::vector<Eigen::Vector3d>& tri_vertices_W, const Rgba& color);
  // Finishes the frame and returns it with row 0 at the top. Draws with colour alpha < 1 are
  // deferred to here: blended over all opaque geometry, in call order, without depth writes.
  Image endFrame();

 private:
  struct GpuMesh {
    unsigned int vertex_array = 0;
    unsigned int buffers[4] = {0, 0, 0, 0};  // positions, normals, colours, indices
    int index_count = 0;
  };
  enum class Primitive { kMesh, kMeshInstances, kLines, kTriangles };
  struct DeferredDraw {
    Primitive primitive;
    MeshId mesh;
    Eigen::Matrix4f model;
    Rgba color;
    std::vector<Eigen::Vector3f> vertices_W;
    float width_px;
    std::vector<float> instance_data;  // kMeshInstances: kInstanceFloats per instance
    Shading shading = Shading::Lit;    // kMesh
  };

  void createFramebuffer(int requested_samples);
  void requireFrame(const char* what) const;
  void submitMesh(MeshId mesh, const Eigen::Matrix4f& model, const Rgba& color, Shading shading);
  void submitInstances(MeshId mesh, const std::vector<float>& instance_data);
  void requireMesh(MeshId mesh, const char* what) const;
  void submitDynamic(Primitive primitive, const std::vector<Eigen::Vector3f>& vertices_W,
                     const Rgba& color, float width_px);
  static std::vector<Eigen::Vector3f> toFloat(const std::vector<Eigen::Vector3d>& points);

  int width_;
  int height_;
  std::unique_ptr<GlContext> context_;
  int msaa_samples_ = 1;
  unsigned int framebuffer_ = 0;            // multisampled target, 0 = the context's own buffer
  unsigned int frame_target_ = 0;           // the current frame's: framebuffer_ or 0
  unsigned int renderbuffers_[2] = {0, 0};  // colour, depth
  unsigned int mesh_program_ = 0;
  unsigned int flat_program_ = 0;
  unsigned int line_program_ = 0;
  unsigned int instanced_program_ = 0;
  unsigned int instance_buffer_ = 0;
  unsigned int dynamic_vertex_array_ = 0;
  unsigned int dynamic_buffer_ = 0;
  std::vector<GpuMesh> meshes_;

  bool in_frame_ = false;
  int frame_width_ = 0;
  int frame_height_ = 0;
  Eigen::Matrix4f view_;
  Eigen::Matrix4f projection_;
  bool orthographic_ = false;
  std::vector<DeferredDraw> deferred_;
};

}  // namespace asr::sim
