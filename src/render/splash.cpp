// Spray droplets (see splash.h).
#include "render/splash.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

namespace sumyeon {
namespace {
constexpr size_t kMaxDrops = 4000;
constexpr float kTwoPi = 6.28318531f;
}  // namespace

std::string Splash::build() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);  // xyz, size
  glBindVertexArray(0);
  return program_.build("render_splash_vs", "render_splash_fs");
}

float Splash::random() {
  seed_ = seed_ * 1664525u + 1013904223u;
  return static_cast<float>(seed_ >> 8) / 16777216.0f;
}

void Splash::spawn(const Body& body) {
  float speed = glm::length(body.velocity);
  float radius = body.extent();
  int count = std::clamp(static_cast<int>(speed * radius * 60.0f), 20, 400);
  glm::vec3 at(body.position.x, 0.0f, body.position.z);
  glm::vec3 along(body.velocity.x, 0.0f, body.velocity.z);
  for (int i = 0; i < count && drops_.size() < kMaxDrops; ++i) {
    float a = kTwoPi * random(), r = radius * (0.6f + 0.6f * random());
    glm::vec3 out(std::cos(a), 0.0f, std::sin(a));
    // Up and outward with the impact's speed, leaning with the body's horizontal travel.
    glm::vec3 v = out * (0.15f + 0.35f * random()) * speed + along * 0.25f * random();
    v.y = (0.25f + 0.45f * random()) * speed;
    drops_.push_back({at + out * r, v, 0.6f + 0.8f * random(), 0.02f + 0.05f * random() * radius * 4.0f});
  }
}

void Splash::update(const std::vector<Body>& bodies, float dt) {
  for (const Body& b : bodies) {
    int& done = seen_[b.id];
    if (b.contacts > done) spawn(b);
    done = b.contacts;
  }
  for (Drop& d : drops_) {
    d.velocity.y -= kGravity * dt;
    d.velocity *= 1.0f - 0.4f * dt;  // a little air drag
    d.position += d.velocity * dt;
    d.life -= dt;
  }
  drops_.erase(std::remove_if(drops_.begin(), drops_.end(),
                              [](const Drop& d) { return d.life <= 0.0f || d.position.y < -0.05f; }),
               drops_.end());
}

void Splash::draw(const FrameView& view) const {
  if (drops_.empty() || !program_.id()) return;
  std::vector<float> data;
  data.reserve(drops_.size() * 4);
  for (const Drop& d : drops_) data.insert(data.end(), {d.position.x, d.position.y, d.position.z, d.size});
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(view.viewProj));
  glUniform1f(program_.uniform("u_pixelsPerMetre"), static_cast<float>(view.height) * view.projection[1][1] * 0.5f);
  glm::vec3 sunView = glm::normalize(glm::mat3(view.view) * view.sun);
  glUniform3fv(program_.uniform("u_sunView"), 1, glm::value_ptr(sunView));
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
  glBindVertexArray(vao_);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(drops_.size()));
  glBindVertexArray(0);
}

void Splash::release() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  vao_ = vbo_ = 0;
  program_.release();
}

void Splash::abandon() {
  vao_ = vbo_ = 0;
  program_.abandon();
}

}  // namespace sumyeon
