#version 330 core
#extension GL_ARB_conservative_depth : enable
// Intersects the fragment's ray with the sphere, writes the true depth (never nearer than the
// quad: depth_greater keeps early depth rejection) and shades. The edge is antialiased by
// coverage (alpha to coverage with multisampling).
in vec3 v_point;
flat in vec3 v_center;
flat in vec3 v_color;
#ifdef MARKING
flat in mat3 v_body;
#endif

uniform mat4 projection;
uniform float radius;
uniform int ortho;
uniform int lighting;
uniform float pixel_size;  // view units per pixel (ortho), or per pixel per unit depth

layout(depth_greater) out float gl_FragDepth;
out vec4 frag_color;

#ifdef MARKING
// How much of a fragment lies inside the region f > 0 (f smooth), antialiased over a pixel.
float inside(float f) { return clamp(0.5 + f / max(fwidth(f), 1e-6), 0.0, 1.0); }

// The marking on a ball of colour c at body-frame normal b, in an ink that stands out of c (dark
// on light balls, light on dark ones): a band on the equator |b.z| < 0.16 with a dot of the
// other shade on it at +x, and a dot at the +z pole, so that a turn about any axis shows.
vec3 marked(vec3 c, vec3 b) {
  bool light_ball = dot(c, vec3(0.30, 0.59, 0.11)) > 0.42;
  vec3 ink = light_ball ? 0.22 * c : mix(c, vec3(1.0), 0.85);
  vec3 other = light_ball ? vec3(0.97) : 0.15 * c;
  c = mix(c, ink, inside(0.16 - abs(b.z)));
  c = mix(c, ink, inside(b.z - 0.93));
  c = mix(c, other, inside(b.x - 0.96));
  return c;
}
#endif

void main() {
  vec3 o = ortho == 1 ? vec3(v_point.xy, 0.0) : vec3(0.0);
  vec3 d = ortho == 1 ? vec3(0.0, 0.0, -1.0) : normalize(v_point);
  vec3 oc = v_center - o;
  float b = dot(d, oc);
  float miss2 = dot(oc, oc) - b * b;  // squared distance of the ray from the centre
  float dist = sqrt(max(miss2, 0.0));
  float px = ortho == 1 ? pixel_size : pixel_size * max(b, 1e-6);
  float coverage = clamp(0.5 + (radius - dist) / px, 0.0, 1.0);
#ifndef MARKING
  if (coverage <= 0.0) discard;  // no derivatives below: discarded at once
#endif
  // Nearest hit; on the antialiased rim outside the silhouette, the silhouette point.
  float t = b - sqrt(max(radius * radius - miss2, 0.0));
  vec3 hit = o + t * d;
  vec3 n = normalize(hit - v_center);  // (outside the silhouette, where it is discarded, any)
  vec4 clip = projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  vec3 c = v_color;
#ifdef MARKING
  c = marked(c, transpose(v_body) * n);  // rough balls: the band and dots of their body frame
#endif
  vec3 base = c;
  if (lighting == 1) {
    vec3 l = normalize(vec3(-0.45, 0.55, 0.70));
    vec3 h = normalize(l - d);
    float diffuse = max(dot(n, l), 0.0);
    float specular = pow(max(dot(n, h), 0.0), 48.0);
    c = base * (0.32 + 0.68 * diffuse) + vec3(0.28 * specular);
  }
#ifdef MARKING
  // Discarded only now: the marking's fwidth needs every fragment of its 2x2 quad still running
  // (derivatives after a discard are undefined in non-uniform control flow).
  if (coverage <= 0.0) discard;
#endif
  frag_color = vec4(c, coverage);
}
