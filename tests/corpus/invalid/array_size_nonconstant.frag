// array sized by a uniform.
// E: 11:18 constant
#version 120

uniform int sampleCount;
uniform sampler2D colorMap;
varying vec2 texCoord;

void main()
{
    float weights[sampleCount];
    weights[0] = texture2D(colorMap, texCoord).r;
    gl_FragColor = vec4(weights[0]);
}
