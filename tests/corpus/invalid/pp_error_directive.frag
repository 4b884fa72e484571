// #error in a disabled-feature branch.
// E: 8:1 feature not supported
#version 110

#define USE_SHADOWS 1

#if USE_SHADOWS
#error feature not supported on this profile
#endif

void main()
{
    gl_FragColor = vec4(1.0);
}
