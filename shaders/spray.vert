#version 330 core
// Diffuse particles (spray, foam) as point sprites of world radius uRadius, drawn
// uDepthBias [m] nearer the eye than they are, so foam lying on the surface is not hidden
// under it.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aAttribute;  // x: opacity in [0, 1]
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uRadius;
uniform float uPixelsPerUnit;  // viewport height * projection[1][1] / 2
uniform float uDepthBias;
uniform float uNear;
out float vOpacity;
void main() {
    vec4 viewPos = uView * vec4(aPosition, 1.0);
    float distance = max(-viewPos.z, 1e-4);
    float size = 2.0 * uRadius * uPixelsPerUnit / distance;
    // A sprite smaller than a pixel is drawn as one pixel with its coverage as opacity.
    vOpacity = aAttribute.x * min(size * size, 1.0);
    gl_PointSize = max(size, 1.0);
    viewPos.z = min(viewPos.z + uDepthBias, -1.001 * uNear);
    gl_Position = uProjection * viewPos;
}
