#version 330 core
// Two-light headlight shading. Flat shading takes the face normal from screen-space
// derivatives of the position, so no per-face vertex copies are needed.
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec4 u_color;
uniform int u_flat;      // 1: face normals, 0: interpolated vertex normals
uniform float u_wire;    // > 0: draw as flat colour (wireframe pass)
uniform vec3 u_key_offset;  // the key light comes from (view + u_key_offset), world space
uniform vec3 u_light;       // colour of both lights
out vec4 frag_color;
void main() {
  if (u_wire > 0.0) { frag_color = u_color; return; }
  vec3 n = u_flat == 1 ? normalize(cross(dFdx(v_world), dFdy(v_world))) : normalize(v_normal);
  vec3 view = normalize(u_eye - v_world);
  if (dot(n, view) < 0.0) n = -n;  // back faces shade like front faces
  vec3 key = normalize(view + u_key_offset);
  float diffuse = max(dot(n, key), 0.0) * 0.75 + max(dot(n, view), 0.0) * 0.25;
  vec3 h = normalize(key + view);
  float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.25;
  vec3 c = (u_color.rgb * (0.22 + 0.78 * diffuse) + vec3(spec)) * u_light;
  frag_color = vec4(c, u_color.a);
}
