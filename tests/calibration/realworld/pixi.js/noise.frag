// source: pixi.js@8.23.0 lib/filters/defaults/noise/noise.frag.mjs (the exported GLSL string)
// license: MIT
// verbatim: lines 7-42
// NoiseFilter: random noise added to un-premultiplied colour.
// wrapper: #version 330 (PixiJS compiles its GLSL ES 3.00 sources with #version 300 es)
#version 330

in vec2 vTextureCoord;
in vec4 vColor;

out vec4 finalColor;

uniform float uNoise;
uniform float uSeed;
uniform sampler2D uTexture;

float rand(vec2 co)
{
    return fract(sin(dot(co.xy, vec2(12.9898, 78.233))) * 43758.5453);
}

void main()
{
    vec4 color = texture(uTexture, vTextureCoord);
    float randomValue = rand(gl_FragCoord.xy * uSeed);
    float diff = (randomValue - 0.5) *  uNoise;

    // Un-premultiply alpha before applying the color matrix. See issue #3539.
    if (color.a > 0.0) {
        color.rgb /= color.a;
    }

    color.r += diff;
    color.g += diff;
    color.b += diff;

    // Premultiply alpha again.
    color.rgb *= color.a;

    finalColor = color;
}
