// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-blur-filters/gaussianblur.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 15-78
// separable Gaussian blur.
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (sample action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
// template interpolations evaluated: ${MAX_GAUSSIAN_BLUR_RADIUS} = 32, ${Math.ceil(MAX_GAUSSIAN_BLUR_RADIUS / 2)} = 16 (those lines are not verbatim)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
#define GAUSSIAN_BLUR_MAX_RADIUS 32.0
#define GAUSSIAN_BLUR_MAX_PAIRS 16

layout(std140) uniform gaussianBlurUniforms {
  float radius;
  vec2 delta;
} gaussianBlur;

vec4 gaussianBlur_applySample(vec4 color) {
  return vec4(color.rgb * color.a, color.a);
}

float gaussianBlur_getEffectiveRadius() {
  return clamp(gaussianBlur.radius, 0.0, GAUSSIAN_BLUR_MAX_RADIUS);
}

float gaussianBlur_getSigma(float radius) {
  return max(radius / 3.0, 0.00001);
}

float gaussianBlur_getWeight(float offset, float sigma) {
  float normalizedOffset = offset / sigma;
  return exp(-0.5 * normalizedOffset * normalizedOffset);
}

vec4 gaussianBlur_sampleColor(sampler2D source, vec2 texSize, vec2 texCoord) {
  float effectiveRadius = gaussianBlur_getEffectiveRadius();
  if (effectiveRadius <= 0.0) {
    return texture(source, texCoord);
  }

  vec2 adjustedDelta = gaussianBlur.delta / texSize;
  float sigma = gaussianBlur_getSigma(effectiveRadius);
  float centerWeight = gaussianBlur_getWeight(0.0, sigma);

  vec4 color = vec4(0.0);
  float totalWeight = centerWeight;

  vec4 centerColor = gaussianBlur_applySample(texture(source, texCoord));
  color += centerColor * centerWeight;

  for (int pairIndex = 0; pairIndex < GAUSSIAN_BLUR_MAX_PAIRS; pairIndex++) {
    float firstOffset = float(pairIndex * 2 + 1);
    if (firstOffset > effectiveRadius) {
      continue;
    }

    float secondOffset = firstOffset + 1.0;
    float firstWeight = gaussianBlur_getWeight(firstOffset, sigma);
    float secondWeight = secondOffset <= effectiveRadius ? gaussianBlur_getWeight(secondOffset, sigma) : 0.0;
    float combinedWeight = firstWeight + secondWeight;
    float combinedOffset =
      (firstOffset * firstWeight + secondOffset * secondWeight) / max(combinedWeight, 0.00001);

    vec4 positiveColor = gaussianBlur_applySample(texture(source, texCoord + adjustedDelta * combinedOffset));
    vec4 negativeColor = gaussianBlur_applySample(texture(source, texCoord - adjustedDelta * combinedOffset));
    color += (positiveColor + negativeColor) * combinedWeight;
    totalWeight += combinedWeight * 2.0;
  }

  color /= totalWeight;
  color.rgb /= color.a + 0.00001;

  return color;
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = gaussianBlur_sampleColor(sourceTexture, texSize, texCoord);
}
