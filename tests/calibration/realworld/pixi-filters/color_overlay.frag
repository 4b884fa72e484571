// source: pixi-filters@6.1.5 lib/color-overlay/color-overlay2.mjs (the exported GLSL string, JSON-unescaped)
// license: MIT
// verbatim: lines 7-17
// colour overlay.
// wrapper: #version 330 (PixiJS compiles these GLSL ES 3.00 filter sources with #version 300 es)
#version 330
in vec2 vTextureCoord;
out vec4 finalColor;

uniform sampler2D uTexture;
uniform vec3 uColor;
uniform float uAlpha;

void main(void) {
    vec4 c = texture(uTexture, vTextureCoord);
    finalColor = vec4(mix(c.rgb, uColor * c.a, uAlpha), c.a);
}
