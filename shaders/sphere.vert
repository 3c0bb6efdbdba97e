#version 330 core
// Ray-cast sphere impostor: one quad per ball, tangent to the sphere on the side facing the eye
// and one radius wide, so it covers the silhouette and every hit lies behind it. Compiled twice:
// as it is, and with MARKING defined (rough balls: their body frame goes to the fragments).
layout(location = 0) in vec2 corner;       // (-1,-1) .. (1,1)
layout(location = 1) in vec3 center;       // world
layout(location = 2) in vec3 color;
#ifdef MARKING
layout(location = 3) in vec4 orientation;  // unit quaternion (x, y, z, w), body to world
#endif

uniform mat4 view;
uniform mat4 projection;
uniform float radius;
uniform int ortho;

out vec3 v_point;    // view-space point on the quad
flat out vec3 v_center;
flat out vec3 v_color;
#ifdef MARKING
flat out mat3 v_body;  // body to view: the marking's frame

// The rotation matrix of a unit quaternion (columns: the body axes in world coordinates).
mat3 rotation(vec4 q) {
  float x = q.x, y = q.y, z = q.z, w = q.w;
  return mat3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),
              2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),
              2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));
}
#endif

void main() {
  vec3 c = (view * vec4(center, 1.0)).xyz;
  vec3 dir = ortho == 1 ? vec3(0.0, 0.0, -1.0) : normalize(c);  // eye to centre
  vec3 up = abs(dir.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(dir, up));
  vec3 w = cross(u, dir);
  // Slightly larger than the radius: room for the antialiased edge.
  vec3 p = c - radius * dir + 1.08 * radius * (corner.x * u + corner.y * w);
  v_point = p;
  v_center = c;
  v_color = color;
#ifdef MARKING
  v_body = mat3(view) * rotation(orientation);
#endif
  gl_Position = projection * vec4(p, 1.0);
}
