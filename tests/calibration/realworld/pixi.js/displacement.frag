// source: pixi.js@8.23.0 lib/filters/defaults/displacement/displacement.frag.mjs (the exported GLSL string)
// license: MIT
// verbatim: lines 7-29
// DisplacementFilter: offset by a rotated map texture.
// wrapper: #version 330 (PixiJS compiles its GLSL ES 3.00 sources with #version 300 es)
#version 330

in vec2 vTextureCoord;
in vec2 vFilterUv;

out vec4 finalColor;

uniform sampler2D uTexture;
uniform sampler2D uMapTexture;

uniform vec4 uInputClamp;
uniform highp vec4 uInputSize;
uniform mat2 uRotation;
uniform vec2 uScale;

void main()
{
    vec4 map = texture(uMapTexture, vFilterUv);
    
    vec2 offset = uInputSize.zw * (uRotation * (map.xy - 0.5)) * uScale; 

    finalColor = texture(uTexture, clamp(vTextureCoord + offset, uInputClamp.xy, uInputClamp.zw));
}
