// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-adjust-filters/persistence.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-24
// persistence: blend with the previous frame.
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (filter action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
uniform sampler2D persistenceTexture;

float persistence_getCoverage(vec4 color) {
  return max(color.a, max(color.r, max(color.g, color.b)));
}

vec4 persistence_filterColor_ext(vec4 color, vec2 texSize, vec2 texCoord) {
  vec4 previous = texture(persistenceTexture, texCoord);
  vec3 accumulatedColor = min(mix(color.rgb * 4.0, previous.rgb, vec3(0.9)), vec3(1.0));
  float accumulatedAlpha = max(persistence_getCoverage(color), previous.a * 0.9);
  return vec4(accumulatedColor, accumulatedAlpha);
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = texture(sourceTexture, texCoord);
  fragColor = persistence_filterColor_ext(fragColor, texSize, texCoord);
}
