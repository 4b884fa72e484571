// call to a function that is never declared.
// E: 9:20 undefined function
#version 110

varying vec2 texCoord;

void main()
{
    float shadow = computeShadow(texCoord);
    gl_FragColor = vec4(shadow);
}
