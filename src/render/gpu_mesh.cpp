// Meshes in GL buffers (see gpu_mesh.h).
#include "render/gpu_mesh.h"

namespace sumyeon {

MeshData toMeshData(const Mesh& mesh) {
  MeshData data;
  data.positions = mesh.positions;
  data.normals = mesh.normals;
  data.indices.assign(mesh.indices.begin(), mesh.indices.end());
  return data;
}

void GpuMesh::upload(const MeshData& data) {
  release();
  std::vector<float> interleaved;
  interleaved.reserve(data.positions.size() * 6);
  for (size_t i = 0; i < data.positions.size(); ++i) {
    glm::vec3 n = i < data.normals.size() ? data.normals[i] : glm::vec3(0, 1, 0);
    const glm::vec3& p = data.positions[i];
    interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
  }
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
               interleaved.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(uint32_t)),
               data.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  count_ = static_cast<GLsizei>(data.indices.size());
  mode_ = data.mode;
}

void GpuMesh::draw() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  glDrawElements(mode_, count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void GpuMesh::release() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ibo_) glDeleteBuffers(1, &ibo_);
  abandon();
}

}  // namespace sumyeon
