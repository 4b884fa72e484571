// source: @luma.gl/shadertools@9.4.2 src/modules/lighting/no-material/dirlight.ts (and the modules it depends on)
// license: MIT
// verbatim: lines 12-23
// dirlight module: one directional light applied to a fragment colour.
// wrapper: #version 330 (luma.gl uses #version 300 es), the varyings/output and a main() that calls the module the way a luma.gl application's fragment shader does
// module dirlight: src/modules/lighting/no-material/dirlight.ts inlined verbatim
#version 330
precision highp float;
uniform sampler2D uTexture;
in vec2 vUV;
layout(location = 0) out vec4 fragColor;
layout(std140) uniform dirlightUniforms {
  vec3 lightDirection;
} dirlight;

in vec3 dirlight_vNormal;

// Returns color attenuated by angle from light source
vec4 dirlight_filterColor(vec4 color) {
  float d = abs(dot(dirlight_vNormal, normalize(dirlight.lightDirection)));
  return vec4(color.rgb * d, color.a);
}

void main() {
  fragColor = dirlight_filterColor(texture(uTexture, vUV));
}
