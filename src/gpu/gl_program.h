// A GL program from two embedded shader bodies: prepends the prelude, compiles, links,
// and keeps the log as a message naming the shader. uniform() asks GL for a location each
// call (nothing is cached).
#pragma once

#include <string>

#include "gpu/gl.h"

namespace sumyeon {

// NOTE: every body in shaders/ is GLSL ES 3.00 without a version line; glslPrelude()
// (glsl_shared.h: version, precisions, shared sizes, shaders/prelude.glsl) is prepended.

// The embedded source of shaders/<name>.glsl, or nullptr (generated: shader_sources.cpp).
const char* shaderSource(const std::string& name);

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  // Builds from shaders/<vertex>.glsl and shaders/<fragment>.glsl; "" or the error.
  // `defines` (#define lines) go before the fragment body: a variant of one shader.
  std::string build(const std::string& vertex, const std::string& fragment, const std::string& defines = "");
  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
  // A lost context took the program: forget the id without deleting it.
  void abandon() { id_ = 0; }
  void release();

 private:
  GLuint id_ = 0;
};

}  // namespace sumyeon
