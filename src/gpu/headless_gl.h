// A native OpenGL ES 3.0 context without a visible window (GLFW over EGL), for the tests and
// the command-line tools. Native only: in the browser the web glue makes the WebGL2 context.
#pragma once

#include <string>

struct GLFWwindow;

namespace sumyeon {

class HeadlessGl {
 public:
  // Creates a hidden window with an ES 3.0 context and makes it current. Check ok().
  HeadlessGl();
  ~HeadlessGl();
  HeadlessGl(const HeadlessGl&) = delete;
  HeadlessGl& operator=(const HeadlessGl&) = delete;

  bool ok() const { return error_.empty(); }
  // Why there is no context, in words that say what to do (e.g. run under xvfb-run).
  const std::string& error() const { return error_; }
  std::string renderer() const;

 private:
  GLFWwindow* window_ = nullptr;
  std::string error_;
};

}  // namespace sumyeon
