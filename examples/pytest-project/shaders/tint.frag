// A small ps_2_0 shader: a texture tinted by a uniform colour.
#version 110
uniform sampler2D colorMap;
uniform vec3 tint;
varying vec2 texCoord;

void main() {
    vec4 texel = texture2D(colorMap, texCoord);
    gl_FragColor = vec4(texel.rgb * tint, 1.0);
}
