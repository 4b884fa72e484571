// #ifdef without #endif.
// E: 7:1 unterminated
#version 110

uniform float ambient;

#ifdef SELF_SHADOW
uniform float shadowBias;

void main()
{
    gl_FragColor = vec4(ambient);
}
