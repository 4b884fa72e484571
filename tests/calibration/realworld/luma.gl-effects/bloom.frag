// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-blur-filters/bloom.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-44
// single-pass bloom: threshold and blurred taps.
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (sample action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform bloomUniforms {
  float radius;
  float threshold;
  float intensity;
} bloom;

vec3 bloom_extract(vec3 sampleColor) {
  float luminance = dot(sampleColor, vec3(0.2126, 0.7152, 0.0722));
  float normalizedThreshold = max(1.0 - bloom.threshold, 0.00001);
  float bloomAmount = clamp((luminance - bloom.threshold) / normalizedThreshold, 0.0, 1.0);
  return sampleColor * bloomAmount;
}

vec4 bloom_sampleColor(sampler2D source, vec2 texSize, vec2 texCoord) {
  vec4 baseColor = texture(source, texCoord);
  vec2 texel = vec2(bloom.radius) / texSize;
  vec3 bloomColor = vec3(0.0);
  float total = 0.0;

  for (float x = -1.0; x <= 1.0; x++) {
    for (float y = -1.0; y <= 1.0; y++) {
      float weight = (x == 0.0 && y == 0.0) ? 4.0 : ((x == 0.0 || y == 0.0) ? 2.0 : 1.0);
      vec2 offset = vec2(x, y) * texel;
      vec3 sampleColor = texture(source, texCoord + offset).rgb;
      bloomColor += bloom_extract(sampleColor) * weight;
      total += weight;
    }
  }

  bloomColor /= total;
  return vec4(baseColor.rgb + bloomColor * bloom.intensity, baseColor.a);
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = bloom_sampleColor(sourceTexture, texSize, texCoord);
}
