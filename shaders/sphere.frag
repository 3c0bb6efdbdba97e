#version 330 core
#extension GL_ARB_conservative_depth : enable
// Intersects the fragment's ray with the sphere, writes the true depth (never nearer than the
// quad: depth_greater keeps early depth rejection) and shades. The edge is antialiased by
// coverage (alpha to coverage with multisampling).
in vec3 v_point;
flat in vec3 v_center;
flat in vec3 v_color;

uniform mat4 projection;
uniform float radius;
uniform int ortho;
uniform int lighting;
uniform float pixel_size;  // view units per pixel (ortho), or per pixel per unit depth

layout(depth_greater) out float gl_FragDepth;
out vec4 frag_color;

void main() {
  vec3 o = ortho == 1 ? vec3(v_point.xy, 0.0) : vec3(0.0);
  vec3 d = ortho == 1 ? vec3(0.0, 0.0, -1.0) : normalize(v_point);
  vec3 oc = v_center - o;
  float b = dot(d, oc);
  float miss2 = dot(oc, oc) - b * b;  // squared distance of the ray from the centre
  float dist = sqrt(max(miss2, 0.0));
  float px = ortho == 1 ? pixel_size : pixel_size * max(b, 1e-6);
  float coverage = clamp(0.5 + (radius - dist) / px, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  // Nearest hit; on the antialiased rim outside the silhouette, the silhouette point.
  float t = b - sqrt(max(radius * radius - miss2, 0.0));
  vec3 hit = o + t * d;
  vec3 n = normalize(hit - v_center);
  vec4 clip = projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  vec3 c = v_color;
  if (lighting == 1) {
    vec3 l = normalize(vec3(-0.45, 0.55, 0.70));
    vec3 h = normalize(l - d);
    float diffuse = max(dot(n, l), 0.0);
    float specular = pow(max(dot(n, h), 0.0), 48.0);
    c = v_color * (0.32 + 0.68 * diffuse) + vec3(0.28 * specular);
  }
  frag_color = vec4(c, coverage);
}
