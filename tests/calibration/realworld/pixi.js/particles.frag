// source: pixi.js@8.23.0 lib/scene/particle-container/shared/shader/particles.frag.mjs (the exported GLSL string)
// license: MIT
// verbatim: lines 8-16
// ParticleContainer fragment shader.
// wrapper: #version 100 and precision (PixiJS adds precision; this source is written in ES 1.00 style)
#version 100
precision highp float;
varying vec2 vUV;
varying vec4 vColor;

uniform sampler2D uTexture;

void main(void){
    vec4 color = texture2D(uTexture, vUV) * vColor;
    gl_FragColor = color;
}
