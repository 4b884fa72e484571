// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-fun-filters/magnify.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-32
// magnifying glass with a border.
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (sample action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform magnifyUniforms {
  vec2 screenXY;
  float radiusPixels;
  float zoom;
  float borderWidthPixels;
  vec4 borderColor;
} magnify;

vec4 magnify_sampleColor(sampler2D source, vec2 texSize, vec2 texCoord) {
  vec2 pos = vec2(magnify.screenXY.x, 1.0 - magnify.screenXY.y);
  float dist = distance(texCoord * texSize, pos * texSize);
  if (dist < magnify.radiusPixels) {
    return texture(source, (texCoord - pos) / magnify.zoom + pos);
  }

  if (dist <= magnify.radiusPixels + magnify.borderWidthPixels) {
    return magnify.borderColor;
  }
  return texture(source, texCoord);
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = magnify_sampleColor(sourceTexture, texSize, texCoord);
}
