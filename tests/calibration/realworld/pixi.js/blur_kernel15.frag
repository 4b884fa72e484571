// source: pixi.js@8.23.0 lib/filters/defaults/blur/gl/generateBlurFragSource.mjs (generateBlurFragSource(15))
// license: MIT
// verbatim: none
// Gaussian blur pass generated for kernel size 15 (one tap per interpolated coordinate).
// wrapper: #version 330 (PixiJS compiles its GLSL ES 3.00 sources with #version 300 es)
// generated: the text generateBlurFragSource(15) returns (template and GAUSSIAN_VALUES[15] from lib/filters/defaults/blur/), reproduced outside JavaScript; no line is a verbatim copy
#version 330
in vec2 vBlurTexCoords[15];
uniform sampler2D uTexture;
uniform vec4 uInputClamp;
out vec4 finalColor;
void main(void)
{
    finalColor = texture(uTexture, clamp(vBlurTexCoords[0], uInputClamp.xy, uInputClamp.zw)) * 0.000489
    + texture(uTexture, clamp(vBlurTexCoords[1], uInputClamp.xy, uInputClamp.zw)) * 0.002403
    + texture(uTexture, clamp(vBlurTexCoords[2], uInputClamp.xy, uInputClamp.zw)) * 0.009246
    + texture(uTexture, clamp(vBlurTexCoords[3], uInputClamp.xy, uInputClamp.zw)) * 0.02784
    + texture(uTexture, clamp(vBlurTexCoords[4], uInputClamp.xy, uInputClamp.zw)) * 0.065602
    + texture(uTexture, clamp(vBlurTexCoords[5], uInputClamp.xy, uInputClamp.zw)) * 0.120999
    + texture(uTexture, clamp(vBlurTexCoords[6], uInputClamp.xy, uInputClamp.zw)) * 0.174697
    + texture(uTexture, clamp(vBlurTexCoords[7], uInputClamp.xy, uInputClamp.zw)) * 0.197448
    + texture(uTexture, clamp(vBlurTexCoords[8], uInputClamp.xy, uInputClamp.zw)) * 0.174697
    + texture(uTexture, clamp(vBlurTexCoords[9], uInputClamp.xy, uInputClamp.zw)) * 0.120999
    + texture(uTexture, clamp(vBlurTexCoords[10], uInputClamp.xy, uInputClamp.zw)) * 0.065602
    + texture(uTexture, clamp(vBlurTexCoords[11], uInputClamp.xy, uInputClamp.zw)) * 0.02784
    + texture(uTexture, clamp(vBlurTexCoords[12], uInputClamp.xy, uInputClamp.zw)) * 0.009246
    + texture(uTexture, clamp(vBlurTexCoords[13], uInputClamp.xy, uInputClamp.zw)) * 0.002403
    + texture(uTexture, clamp(vBlurTexCoords[14], uInputClamp.xy, uInputClamp.zw)) * 0.000489
;
}
