#define GL_GLEXT_PROTOTYPES
#include "sim/render/shaders.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace asr::sim {

namespace {

// Lighting shared by plain and instanced meshes.
constexpr const char* kLitFragmentShader = R"(#version 330 core
in vec3 vNormalW;
in vec3 vPositionE;
in vec4 vColor;
uniform mat4 uView;
uniform vec4 uColor;
uniform vec3 uLightDirW;  // unit, towards the light
uniform bool uOrthographic;
uniform bool uUnlit;
out vec4 fragColor;
const float kAmbient = 0.3;
const float kSun = 0.5;
const float kHeadlight = 0.4;
void main() {
  vec4 albedo = uColor * vColor;
  if (uUnlit) {
    fragColor = albedo;
    return;
  }
  vec3 nW = normalize(vNormalW);
  vec3 nE = mat3(uView) * nW;
  vec3 toEyeE = uOrthographic ? vec3(0.0, 0.0, 1.0) : normalize(-vPositionE);
  // Culling is off and meshes may be open or wound inconsistently: light the visible side.
  if (dot(nE, toEyeE) < 0.0) {
    nW = -nW;
    nE = -nE;
  }
  float light = kAmbient + kSun * max(dot(nW, uLightDirW), 0.0) +
                kHeadlight * max(dot(nE, toEyeE), 0.0);
  fragColor = vec4(min(albedo.rgb * light, vec3(1.0)), albedo.a);
}
)";

constexpr const char* kInstancedMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
layout(location = 3) in mat4 aModel;         // per instance: object to world
layout(location = 7) in mat3 aNormalMatrix;  // per instance
layout(location = 10) in vec4 aInstanceColor;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vNormalW;
out vec3 vPositionE;
out vec4 vColor;
void main() {
  vec4 positionE = uView * (aModel * vec4(aPosition, 1.0));
  vNormalW = aNormalMatrix * aNormal;
  vPositionE = positionE.xyz;
  vColor = aColor * aInstanceColor;
  gl_Position = uProjection * positionE;
}
)";

}  // namespace

const ShaderSources kMeshShader{
    R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
uniform mat4 uModel;         // object to world
uniform mat3 uNormalMatrix;  // object to world, for normals
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vNormalW;
out vec3 vPositionE;
out vec4 vColor;
void main() {
  vec4 positionW = uModel * vec4(aPosition, 1.0);
  vec4 positionE = uView * positionW;
  vNormalW = uNormalMatrix * aNormal;
  vPositionE = positionE.xyz;
  vColor = aColor;
  gl_Position = uProjection * positionE;
}
)",
    nullptr, kLitFragmentShader};

const ShaderSources kInstancedMeshShader{kInstancedMeshVertexShader, nullptr, kLitFragmentShader};

namespace {

constexpr const char* kWorldVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uView;
uniform mat4 uProjection;
void main() { gl_Position = uProjection * uView * vec4(aPosition, 1.0); }
)";

constexpr const char* kUniformColorFragmentShader = R"(#version 330 core
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; }
)";

}  // namespace

const ShaderSources kFlatShader{kWorldVertexShader, nullptr, kUniformColorFragmentShader};

const ShaderSources kLineShader{kWorldVertexShader,
                                R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 uViewportPx;
uniform float uWidthPx;
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  // Clip against the near plane (z = -w) before dividing, so segments through the camera work.
  float da = a.z + a.w;
  float db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) a = mix(a, b, da / (da - db));
  if (db < 0.0) b = mix(b, a, db / (db - da));
  vec2 pa = a.xy / a.w * 0.5 * uViewportPx;
  vec2 pb = b.xy / b.w * 0.5 * uViewportPx;
  vec2 along = pb - pa;
  if (dot(along, along) < 1e-12) along = vec2(1.0, 0.0);
  vec2 dir = normalize(along);
  // Half a width sideways and half a width past each end, in pixels, back to clip space.
  vec2 side = vec2(-dir.y, dir.x) * (0.5 * uWidthPx) / (0.5 * uViewportPx);
  vec2 ahead = dir * (0.5 * uWidthPx) / (0.5 * uViewportPx);
  gl_Position = vec4(a.xy + (-ahead + side) * a.w, a.z, a.w); EmitVertex();
  gl_Position = vec4(a.xy + (-ahead - side) * a.w, a.z, a.w); EmitVertex();
  gl_Position = vec4(b.xy + (ahead + side) * b.w, b.z, b.w); EmitVertex();
  gl_Position = vec4(b.xy + (ahead - side) * b.w, b.z, b.w); EmitVertex();
  EndPrimitive();
}
)",
                                kUniformColorFragmentShader};

namespace {

std::string infoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  if (is_program) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

GLuint compile(GLenum stage, const char* source, const char* name, const char* stage_name) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("shader program ") + name + ": " + stage_name +
                             " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

unsigned int buildProgram(const ShaderSources& sources, const char* name) {
  GLuint shaders[3] = {0, 0, 0};
  const GLuint program = glCreateProgram();
  try {
    shaders[0] = compile(GL_VERTEX_SHADER, sources.vertex, name, "vertex");
    if (sources.geometry != nullptr) {
      shaders[1] = compile(GL_GEOMETRY_SHADER, sources.geometry, name, "geometry");
    }
    shaders[2] = compile(GL_FRAGMENT_SHADER, sources.fragment, name, "fragment");
  } catch (...) {
    for (GLuint s : shaders) {
      if (s != 0) glDeleteShader(s);
    }
    glDeleteProgram(program);
    throw;
  }
  for (GLuint s : shaders) {
    if (s != 0) glAttachShader(program, s);
  }
  glLinkProgram(program);
  for (GLuint s : shaders) {
    if (s != 0) glDeleteShader(s);  // flagged; freed with the program
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(program, true);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("shader program ") + name + " does not link: " + log);
  }
  return program;
}

}  // namespace asr::sim
