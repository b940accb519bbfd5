// The cpu backend's way onto the screen: uploads an N x N h[t] array (row-major, row = world
// z) into an R32F texture laid out like GpuWater's state texture (r = h[t], texel (col, row)).
#pragma once

#include <string>
#include <vector>

#include "gpu/gl.h"

namespace sumyeon {

class FieldUploader {
 public:
  FieldUploader() = default;
  ~FieldUploader() { release(); }
  FieldUploader(const FieldUploader&) = delete;
  FieldUploader& operator=(const FieldUploader&) = delete;

  // Returns "" or the error (a size that does not match n * n is refused).
  std::string upload(const float* heights, size_t count, int n);
  std::string upload(const std::vector<float>& heights, int n) {
    return upload(heights.data(), heights.size(), n);
  }
  GLuint texture() const { return texture_; }
  int n() const { return n_; }

  void abandonGlObjects() { texture_ = 0; n_ = 0; }  // after a context loss
  void release();

 private:
  GLuint texture_ = 0;
  int n_ = 0;
};

}  // namespace sumyeon
