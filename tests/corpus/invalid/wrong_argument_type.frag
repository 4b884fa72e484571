// texture2D with a vec3 coordinate.
// E: 10:20 no matching overload
#version 110

uniform sampler2D colorMap;
varying vec3 tsE;

void main()
{
    gl_FragColor = texture2D(colorMap, tsE);
}
