// source: pixi.js@8.23.0 lib/filters/defaults/blur/gl/generateBlurFragSource.mjs (generateBlurFragSource(5))
// license: MIT
// verbatim: none
// Gaussian blur pass generated for kernel size 5 (one tap per interpolated coordinate).
// wrapper: #version 330 (PixiJS compiles its GLSL ES 3.00 sources with #version 300 es)
// generated: the text generateBlurFragSource(5) returns (template and GAUSSIAN_VALUES[5] from lib/filters/defaults/blur/), reproduced outside JavaScript; no line is a verbatim copy
#version 330
in vec2 vBlurTexCoords[5];
uniform sampler2D uTexture;
uniform vec4 uInputClamp;
out vec4 finalColor;
void main(void)
{
    finalColor = texture(uTexture, clamp(vBlurTexCoords[0], uInputClamp.xy, uInputClamp.zw)) * 0.153388
    + texture(uTexture, clamp(vBlurTexCoords[1], uInputClamp.xy, uInputClamp.zw)) * 0.221461
    + texture(uTexture, clamp(vBlurTexCoords[2], uInputClamp.xy, uInputClamp.zw)) * 0.250301
    + texture(uTexture, clamp(vBlurTexCoords[3], uInputClamp.xy, uInputClamp.zw)) * 0.221461
    + texture(uTexture, clamp(vBlurTexCoords[4], uInputClamp.xy, uInputClamp.zw)) * 0.153388
;
}
