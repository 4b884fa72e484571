// Anti-aliased grid lines with screen-space derivatives (OES_standard_derivatives), GLSL ES 1.00.
#version 100
#extension GL_OES_standard_derivatives : enable
precision mediump float;

uniform vec3 lineColor;
uniform vec3 baseColor;
uniform float gridScale;

varying vec2 texCoord;

void main()
{
    vec2 coord = texCoord * gridScale;
    vec2 grid = abs(fract(coord - 0.5) - 0.5) / fwidth(coord);
    float line = min(grid.x, grid.y);
    float coverage = 1.0 - min(line, 1.0);
    float edge = length(vec2(dFdx(coord.x), dFdy(coord.y)));
    gl_FragColor = vec4(mix(baseColor, lineColor, coverage * step(edge, 1.0)), 1.0);
}
