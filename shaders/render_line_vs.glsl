// Lines: the predicted trajectory, the landing ring, the bounding-sphere wireframes, the wave
// lab's outlines and the intensity view's lines.
layout(location = 0) in vec3 a_position;

uniform mat4 u_mvp;

void main() { gl_Position = u_mvp * vec4(a_position, 1.0); }
