// one closing brace too many.
// E: 15:1 unexpected '}'
#version 110

varying vec3 tsL;

void main()
{
    float diffuse = max(tsL.z, 0.0);
    if (diffuse > 0.5) {
        diffuse = 1.0;
    }
    gl_FragColor = vec4(diffuse);
}
}
