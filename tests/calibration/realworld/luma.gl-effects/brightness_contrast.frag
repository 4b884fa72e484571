// source: @luma.gl/effects@9.4.2 src/passes/postprocessing/image-adjust-filters/brightnesscontrast.ts (the GLSL `fs` string)
// license: MIT
// verbatim: lines 12-30
// brightness/contrast adjustment (glfx.js port).
// wrapper: #version 330 (luma.gl uses #version 300 es) and main() of luma.gl's ShaderPassRenderer (filter action, @luma.gl/engine src/passes/get-fragment-shader.ts); textureSize(sourceTexture, 0) there becomes the uniform sourceTextureSize (spirv-cross SM3 output cannot query texture sizes)
#version 330
precision highp float;
uniform sampler2D sourceTexture;
uniform vec2 sourceTextureSize;
in vec2 coordinate;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform brightnessContrastUniforms {
  float brightness;
  float contrast;
} brightnessContrast;

vec4 brightnessContrast_filterColor(vec4 color) {
  color.rgb += brightnessContrast.brightness;
  if (brightnessContrast.contrast > 0.0) {
    color.rgb = (color.rgb - 0.5) / (1.0 - brightnessContrast.contrast) + 0.5;
  } else {
    color.rgb = (color.rgb - 0.5) * (1.0 + brightnessContrast.contrast) + 0.5;
  }
  return color;
}

vec4 brightnessContrast_filterColor_ext(vec4 color, vec2 texSize, vec2 texCoord) {
  return brightnessContrast_filterColor(color);
}

void main() {
  vec2 texCoord = coordinate;
  vec2 texSize = sourceTextureSize;
  fragColor = texture(sourceTexture, texCoord);
  fragColor = brightnessContrast_filterColor_ext(fragColor, texSize, texCoord);
}
