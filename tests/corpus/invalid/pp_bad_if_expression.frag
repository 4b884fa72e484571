// #if with a dangling operator.
// E: 7:13 #if
#version 110

#define STEPS 8

#if STEPS > )
#define MANY_STEPS
#endif

void main()
{
    gl_FragColor = vec4(1.0);
}
