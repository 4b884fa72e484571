// source: @babylonjs/core@9.37.1 Shaders/volumetricLightScattering.fragment.js (volumetricLightScatteringPixelShader)
// license: Apache-2.0
// verbatim: lines 10-18
// volumetric light scattering (god rays), 100 samples toward the light.
// wrapper: #version 100, precision as Babylon adds it, the defines the post-process/material passes
// defines: NUM_SAMPLES 100
#version 100
precision highp float;
#define NUM_SAMPLES 100
uniform highp sampler2D textureSampler;uniform highp sampler2D lightScatteringSampler;uniform float decay;uniform float exposure;uniform float weight;uniform float density;uniform vec2 meshPositionOnScreen;varying vec2 vUV;
#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void) {
#define CUSTOM_FRAGMENT_MAIN_BEGIN
vec2 tc=vUV;vec2 deltaTexCoord=(tc-meshPositionOnScreen.xy);deltaTexCoord*=1.0/float(NUM_SAMPLES)*density;float illuminationDecay=1.0;vec4 color=texture2D(lightScatteringSampler,tc)*0.4;for(int i=0; i<NUM_SAMPLES; i++) {tc-=deltaTexCoord;vec4 dataSample=texture2D(lightScatteringSampler,tc)*0.4;dataSample*=illuminationDecay*weight;color+=dataSample;illuminationDecay*=decay;}
vec4 realColor=texture2D(textureSampler,vUV);gl_FragColor=((vec4((vec3(color.r,color.g,color.b)*exposure),realColor.a))+(realColor*(1.5-0.4)));
#define CUSTOM_FRAGMENT_MAIN_END
}
