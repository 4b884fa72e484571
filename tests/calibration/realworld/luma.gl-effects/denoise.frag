// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-adjust-filters/denoise.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-34
// denoise: 9x9 smart blur weighted by colour distance (glfx.js port).
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (sample action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform denoiseUniforms {
  float strength;
} denoise;

vec4 denoise_sampleColor(sampler2D source, vec2 texSize, vec2 texCoord) {
  float adjustedExponent = 3. + 200. * pow(1. - denoise.strength, 4.);

  vec4 center = texture(source, texCoord);
  vec4 color = vec4(0.0);
  float total = 0.0;
  for (float x = -4.0; x <= 4.0; x += 1.0) {
    for (float y = -4.0; y <= 4.0; y += 1.0) {
      vec4 offsetColor = texture(source, texCoord + vec2(x, y) / texSize);
      float weight = 1.0 - abs(dot(offsetColor.rgb - center.rgb, vec3(0.25)));
      weight = pow(weight, adjustedExponent);
      color += offsetColor * weight;
      total += weight;
    }
  }

  return color / total;
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = denoise_sampleColor(sourceTexture, texSize, texCoord);
}
