// swizzle mixing the xyzw and rgba sets.
// E: 9:20 swizzle
#version 110

varying vec3 tsE;

void main()
{
    vec2 dir = tsE.xr;
    gl_FragColor = vec4(dir, 0.0, 1.0);
}
