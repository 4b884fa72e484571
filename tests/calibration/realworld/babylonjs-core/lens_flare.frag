// source: @babylonjs/core@9.37.1 Shaders/lensFlare.fragment.js (lensFlarePixelShader)
// license: Apache-2.0
// verbatim: lines 8-14
// lens flare element.
// wrapper: #version 100, precision as Babylon adds it
#version 100
precision highp float;
varying vec2 vUV;uniform sampler2D textureSampler;uniform vec4 color;
#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void) {
#define CUSTOM_FRAGMENT_MAIN_BEGIN
vec4 baseColor=texture2D(textureSampler,vUV);gl_FragColor=baseColor*color;
#define CUSTOM_FRAGMENT_MAIN_END
}
