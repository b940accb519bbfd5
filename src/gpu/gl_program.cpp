// GL program helper (see gl_program.h).
#include "gpu/gl_program.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "gpu/glsl_shared.h"

namespace sumyeon {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

// Compiles shaders/<name>.glsl after the prelude and `defines` (#define lines); returns 0
// with `error` set on failure.
GLuint compile(GLenum type, const std::string& name, std::string& error, const std::string& defines = "") {
  const char* body = shaderSource(name);
  if (!body) { error = "shader '" + name + "' is not embedded in this build"; return 0; }
  GLuint shader = glCreateShader(type);
  if (!shader) { error = "glCreateShader failed for '" + name + "' (no GL context?)"; return 0; }
  std::string head = defines.empty() ? std::string() : defines + "#line 1\n";
  const char* parts[3] = {glslPrelude().c_str(), head.c_str(), body};
  glShaderSource(shader, 3, parts, nullptr);
  glCompileShader(shader);
  GLint okFlag = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &okFlag);
  if (okFlag == GL_TRUE) return shader;
  error = "shader '" + name + "' does not compile: " + shaderLog(shader);
  glDeleteShader(shader);
  return 0;
}

}  // namespace

const std::string& glslPrelude() {
  static const std::string prelude = [] {
    std::string s = "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";
    s += "#define SUMYEON_DISKS " + std::to_string(kDisksPerPass) + "\n";
    s += "#define SUMYEON_IMPRINT_VEC4S " + std::to_string(kImprintVec4s * kMaxImprints) + "\n";
    s += "#define SUMYEON_IMPRINT_STRIDE " + std::to_string(kImprintVec4s) + "\n";
    s += "#define SUMYEON_DISPLACE_VEC4S " + std::to_string(kDisplaceVec4s * kDisplaceBatch) + "\n";
    s += "#define SUMYEON_SPONGE_VEC4S " + std::to_string(kSpongeSlots / 4) + "\n";
    s += "#define SUMYEON_MAX_SOURCES " + std::to_string(kMaxSources) + "\n";
    // NOTE: as their bits, so the shader has exactly the core's floats (no decimal to parse).
    auto bits = [&s](const char* name, float v) {
      uint32_t u = 0;
      std::memcpy(&u, &v, sizeof u);
      char line[96];
      std::snprintf(line, sizeof line, "#define %s uintBitsToFloat(0x%08xu)\n", name, u);
      s += line;
    };
    bits("SUMYEON_FLUSH_HEIGHT", kFlushHeight);
    bits("SUMYEON_SOURCE_R2", kSourceRadius2);
    bits("SUMYEON_SOURCE_INV_R2", kSourceInvRadius2);
    bits("SUMYEON_GRID_ORIGIN", kGridOrigin);  // core/grid_coords.h: worldAt, gridCoord
    s += "#line 1\n";
    s += shaderSource("prelude");
    s += "#line 1\n";
    return s;
  }();
  return prelude;
}

GlProgram::~GlProgram() { release(); }

void GlProgram::release() {
  if (id_) glDeleteProgram(id_);
  id_ = 0;
}

std::string GlProgram::build(const std::string& vertex, const std::string& fragment,
                             const std::string& defines) {
  release();
  std::string error;
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
  if (!vs) return error;
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, error, defines);
  if (!fs) { glDeleteShader(vs); return error; }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &linked);
  if (linked == GL_TRUE) return "";
  error = "program '" + vertex + "' + '" + fragment + "' does not link: " + programLog(id_);
  release();
  return error;
}

}  // namespace sumyeon
