// vec3 + vec2.
// E: 11:22 operand
#version 110

varying vec3 tsE;
varying vec2 texCoord;

void main()
{
    vec3 V = normalize(tsE);
    vec3 shifted = V + texCoord;
    gl_FragColor = vec4(shifted, 1.0);
}
