// source: @babylonjs/core@9.37.1 Shaders/anaglyph.fragment.js (anaglyphPixelShader)
// license: Apache-2.0
// verbatim: lines 8-11
// anaglyph post-process: red/cyan combination of two eye images.
// wrapper: #version 100, precision as Babylon adds it
#version 100
precision highp float;
varying vec2 vUV;uniform sampler2D textureSampler;uniform sampler2D leftSampler;
#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void)
{vec4 leftFrag=texture2D(leftSampler,vUV);leftFrag=vec4(1.0,leftFrag.g,leftFrag.b,1.0);vec4 rightFrag=texture2D(textureSampler,vUV);rightFrag=vec4(rightFrag.r,1.0,1.0,1.0);gl_FragColor=vec4(rightFrag.rgb*leftFrag.rgb,1.0);}
