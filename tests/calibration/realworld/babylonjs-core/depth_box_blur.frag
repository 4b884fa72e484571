// source: @babylonjs/core@9.37.1 Shaders/depthBoxBlur.fragment.js (depthBoxBlurPixelShader)
// license: Apache-2.0
// verbatim: lines 10-15
// depth-aware box blur.
// wrapper: #version 100, precision as Babylon adds it, the defines the post-process/material passes
// defines: OFFSET 1
#version 100
precision highp float;
#define OFFSET 1
varying vec2 vUV;uniform sampler2D textureSampler;uniform vec2 screenSize;
#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void)
{vec4 colorDepth=vec4(0.0);for (int x=-OFFSET; x<=OFFSET; x++)
for (int y=-OFFSET; y<=OFFSET; y++)
colorDepth+=texture2D(textureSampler,vUV+vec2(x,y)/screenSize);gl_FragColor=(colorDepth/float((OFFSET*2+1)*(OFFSET*2+1)));}
