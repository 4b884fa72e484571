// source: @babylonjs/core@9.37.1 Shaders/bloomMerge.fragment.js (bloomMergePixelShader)
// license: Apache-2.0
// verbatim: lines 8-12
// bloom merge: add the blurred bloom to the scene.
// wrapper: #version 100, precision as Babylon adds it
#version 100
precision highp float;
uniform sampler2D textureSampler;uniform sampler2D bloomBlur;varying vec2 vUV;uniform float bloomWeight;
#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void)
{gl_FragColor=texture2D(textureSampler,vUV);vec3 blurred=texture2D(bloomBlur,vUV).rgb;gl_FragColor.rgb=gl_FragColor.rgb+(blurred.rgb*bloomWeight); }
