// non-void function that can fall off its end.
// glslang: skip glslangValidator accepts a non-void function without a return on every path (the GLSL spec leaves the value undefined rather than making it an error)
// E: 8:7 return
#version 110

uniform float ambient;

float attenuation(float dist)
{
    if (dist > 0.0)
        return 1.0 / dist;
}

void main()
{
    gl_FragColor = vec4(attenuation(2.0) * ambient);
}
