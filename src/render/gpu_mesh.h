// A mesh in GL buffers: interleaved position and normal (attributes 0 and 1), 32-bit indices,
// one vertex array object. Built from the core's plain Mesh or from render/mesh_shapes.h.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/fish_mesh.h"
#include "gpu/gl.h"

namespace sumyeon {

struct MeshData {
  std::vector<glm::vec3> positions, normals;
  std::vector<uint32_t> indices;
  GLenum mode = GL_TRIANGLES;
};

MeshData toMeshData(const Mesh& mesh);

class GpuMesh {
 public:
  GpuMesh() = default;
  ~GpuMesh() { release(); }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void upload(const MeshData& data);
  void draw() const;
  void release();
  // A lost context took the buffers: forget them without deleting.
  void abandon() { vao_ = vbo_ = ibo_ = 0; count_ = 0; }
  bool empty() const { return count_ == 0; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei count_ = 0;
  GLenum mode_ = GL_TRIANGLES;
};

}  // namespace sumyeon
