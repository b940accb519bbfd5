// The normals pass on its own, usable on any height texture (r = height): the GPU water's
// state texture or the CPU backend's uploaded field (FieldUploader), so both draw alike.
#pragma once

#include <string>
#include <vector>

#include "gpu/gl_program.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

class FieldNormals {
 public:
  FieldNormals() = default;
  ~FieldNormals() { release(); }
  FieldNormals(const FieldNormals&) = delete;
  FieldNormals& operator=(const FieldNormals&) = delete;

  // Renders the normals of `heightTexture` (n x n, r = height, `spacing` metres between
  // vertices) into texture(): RGBA8, xyz = normal * 0.5 + 0.5. Returns "" or the error.
  std::string compute(GLuint heightTexture, int n, float spacing);
  GLuint texture() const { return target_.texture; }
  // The last result read back, n * n * 4 bytes (tests, debugging; stalls the pipeline).
  void read(std::vector<unsigned char>& rgba) const;

  void abandonGlObjects();  // after a context loss; compute() rebuilds on its next call
  void release();

 private:
  std::string prepare(int n);

  GlProgram program_;
  RenderTarget target_;
  GLuint vertexArray_ = 0;
};

}  // namespace sumyeon
