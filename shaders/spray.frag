#version 330 core
// A soft white disc: opacity falls off towards the rim (1 - r^2).
in float vOpacity;
out vec4 fragColor;
void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(p, p);
    if (r2 > 1.0) discard;
    fragColor = vec4(0.93, 0.96, 1.0, vOpacity * (1.0 - r2));
}
