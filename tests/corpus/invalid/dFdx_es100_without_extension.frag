// dFdx in GLSL ES 1.00 without GL_OES_standard_derivatives.
// E: 10:26 GL_OES_standard_derivatives
#version 100
precision mediump float;

varying vec2 texCoord;

void main()
{
    vec2 footprint = abs(dFdx(texCoord));
    gl_FragColor = vec4(footprint, 0.0, 1.0);
}
