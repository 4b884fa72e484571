// source: @babylonjs/core@9.37.1 Shaders/pass.fragment.js (passPixelShader)
// license: Apache-2.0
// verbatim: lines 8-11
// pass-through post-process.
// wrapper: #version 100, precision as Babylon adds it
#version 100
precision highp float;
varying vec2 vUV;uniform sampler2D textureSampler;
#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void) 
{gl_FragColor=texture2D(textureSampler,vUV);}
