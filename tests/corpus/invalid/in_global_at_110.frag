// 'in' storage qualifier on a global at 1.10.
// E: 5:1 in
#version 110

in vec2 texCoord;
uniform sampler2D colorMap;

void main()
{
    gl_FragColor = texture2D(colorMap, texCoord);
}
