// ES fragment shader float declaration with no precision.
// E: 6:9 precision
#version 100

uniform sampler2D colorMap;
varying vec2 texCoord;

void main()
{
    gl_FragColor = texture2D(colorMap, texCoord);
}
