// const initialised from a texture fetch.
// E: 10:26 constant
#version 110

uniform sampler2D normalBumpMap;
varying vec2 texCoord;

void main()
{
    const float height = texture2D(normalBumpMap, texCoord).a;
    gl_FragColor = vec4(height);
}
