#pragma once
// GLSL 3.30 core programs of the renderer and their compilation.

namespace asr::sim {

struct ShaderSources {
  const char* vertex;
  const char* geometry;  // nullptr if the program has no geometry stage
  const char* fragment;
};

// Lit meshes: attributes 0 position, 1 normal, 2 colour (object frame); Lambert from a fixed
// world light plus ambient plus a headlight, normals turned towards the viewer (open meshes).
extern const ShaderSources kMeshShader;
// The same lighting for many copies of one mesh: per-instance model matrix (attributes 3-6),
// normal matrix (7-9) and colour (10), read with divisor 1.
extern const ShaderSources kInstancedMeshShader;
// Unlit world-frame triangles in one colour (attribute 0 position).
extern const ShaderSources kFlatShader;
// World-frame line segments widened to uWidthPx pixels in screen space by a geometry shader, so
// widths above 1 do not depend on wide-line support (deprecated in the core profile).
extern const ShaderSources kLineShader;

// Compiles and links a program (the GL context must be current); returns its GL name. Throws
// std::runtime_error with `name` and the GL info log on a compile or link error.
unsigned int buildProgram(const ShaderSources& sources, const char* name);

}  // namespace asr::sim
