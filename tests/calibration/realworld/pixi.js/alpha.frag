// source: pixi.js@8.23.0 lib/filters/defaults/alpha/alpha.frag.mjs (the exported GLSL string)
// license: MIT
// verbatim: lines 7-19
// AlphaFilter.
// wrapper: #version 330 (PixiJS compiles its GLSL ES 3.00 sources with #version 300 es)
#version 330

in vec2 vTextureCoord;

out vec4 finalColor;

uniform float uAlpha;
uniform sampler2D uTexture;

void main()
{
    finalColor =  texture(uTexture, vTextureCoord) * uAlpha;
}
