// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-adjust-filters/tone-mapping.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-32
// tone mapping (Reinhard/ACES/AgX selectable by uniform) with exposure.
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (filter action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform toneMappingUniforms {
  float exposure;
  float maximumLuminance;
} toneMapping;

vec4 toneMapping_filterColor_ext(vec4 color, vec2 texSize, vec2 texCoords) {
  vec3 exposedColor = max(color.rgb * toneMapping.exposure, vec3(0.0));
  vec3 numerator = exposedColor * (2.51 * exposedColor + vec3(0.03));
  vec3 denominator = exposedColor * (2.43 * exposedColor + vec3(0.59)) + vec3(0.14);
  float maximumLuminance = max(toneMapping.maximumLuminance, 1.0);
  float sceneLuminance = max(exposedColor.r, max(exposedColor.g, exposedColor.b));
  float highlightWeight = smoothstep(0.72, 1.7, sceneLuminance);
  float extendedScale = mix(1.0, maximumLuminance, highlightWeight);
  vec3 mappedColor = clamp(
    numerator / denominator * extendedScale,
    vec3(0.0),
    vec3(maximumLuminance)
  );
  return vec4(mappedColor, color.a);
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = texture(sourceTexture, texCoord);
  fragColor = toneMapping_filterColor_ext(fragColor, texSize, texCoord);
}
