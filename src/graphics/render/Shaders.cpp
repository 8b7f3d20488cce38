// The shaders' sources, compiled and linked with the driver's log on failure.
#include "graphics/render/Shaders.h"

#include <string>

#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

const char* kSolidVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat3 uNormalMat;
out vec3 vWorld;
out vec3 vNormal;
void main() {
  vec4 w = uModel * vec4(aPos, 1.0);
  vWorld = w.xyz;
  vNormal = uNormalMat * aNormal;
  gl_Position = uViewProj * w;
}
)";

const char* kSolidFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
uniform vec4 uColor;
uniform vec3 uToLight;
uniform vec4 uLight;  // ambient, diffuse, specular, shininess
uniform vec3 uEye;
uniform vec3 uToEye;
uniform int uPerspective;
out vec4 fragColor;
void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = uPerspective == 1 ? normalize(uEye - vWorld) : uToEye;
  vec3 l = uToLight;
  float d = max(dot(n, l), 0.0);
  float s = 0.0;
  if (d > 0.0) s = pow(max(dot(n, normalize(l + v)), 0.0), uLight.w);
  vec3 c = uColor.rgb * (uLight.x + uLight.y * d) + vec3(uLight.z * s);
  fragColor = vec4(min(c, vec3(1.0)), uColor.a);
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec4 aClip;
layout(location = 1) in vec4 aColor;
out vec4 vColor;
void main() {
  vColor = aColor;
  gl_Position = aClip;
}
)";

const char* kLineFragment = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)";

// Throws with the driver's log of a shader or program that did not build.
template <class GetInfoLog>
[[noreturn]] void buildFailed(GetInfoLog getInfoLog, GLuint object, const char* name,
                              const char* failure) {
  char log[2048] = {0};
  getInfoLog(object, sizeof log, nullptr, log);
  throw RenderError(std::string("OSMesa renderer: the ") + name + failure + log);
}

GLuint compile(const detail::GlApi& gl, GLenum type, const char* src, const char* name) {
  GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &src, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) buildFailed(gl.GetShaderInfoLog, s, name, " shader does not compile: ");
  return s;
}

GLuint link(const detail::GlApi& gl, const char* vs, const char* fs, const char* name) {
  GLuint v = compile(gl, GL_VERTEX_SHADER, vs, name);
  GLuint f = compile(gl, GL_FRAGMENT_SHADER, fs, name);
  GLuint p = gl.CreateProgram();
  gl.AttachShader(p, v);
  gl.AttachShader(p, f);
  gl.LinkProgram(p);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  GLint ok = 0;
  gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) buildFailed(gl.GetProgramInfoLog, p, name, " program does not link: ");
  return p;
}

}  // namespace

GLuint solidProgram(const detail::GlApi& gl) {
  return link(gl, kSolidVertex, kSolidFragment, "solid");
}

GLuint lineProgram(const detail::GlApi& gl) {
  return link(gl, kLineVertex, kLineFragment, "line");
}

}  // namespace spacearm::graphics::render
