// a statement without its ';'.
// E: 10:47 expected ';'
#version 110

uniform sampler2D colorMap;
varying vec2 texCoord;

void main()
{
    vec4 color = texture2D(colorMap, texCoord)
    gl_FragColor = color;
}
