// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-adjust-filters/noise.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-27
// additive random noise (glfx.js port).
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (filter action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform noiseUniforms {
  float amount;
} noise;

float rand(vec2 co) {
  return fract(sin(dot(co.xy ,vec2(12.9898,78.233))) * 43758.5453);
}

vec4 noise_filterColor_ext(vec4 color, vec2 texSize, vec2 texCoord) {
  float diff = (rand(texCoord) - 0.5) * noise.amount;
  color.r += diff;
  color.g += diff;
  color.b += diff;
  return color;
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = texture(sourceTexture, texCoord);
  fragColor = noise_filterColor_ext(fragColor, texSize, texCoord);
}
