// source: pixi-filters@6.1.5 lib/color-replace/color-replace.mjs (the exported GLSL string, JSON-unescaped)
// license: MIT
// verbatim: lines 7-22
// colour replace within a tolerance.
// wrapper: #version 330 (PixiJS compiles these GLSL ES 3.00 filter sources with #version 300 es)
#version 330
in vec2 vTextureCoord;
out vec4 finalColor;

uniform sampler2D uTexture;
uniform vec3 uOriginalColor;
uniform vec3 uTargetColor;
uniform float uTolerance;

void main(void) {
    vec4 c = texture(uTexture, vTextureCoord);
    vec3 colorDiff = uOriginalColor - (c.rgb / max(c.a, 0.0000000001));
    float colorDistance = length(colorDiff);
    float doReplace = step(colorDistance, uTolerance);
    finalColor = vec4(mix(c.rgb, (uTargetColor + colorDiff) * c.a, doReplace), c.a);
}
