// use of a name never declared.
// E: 11:32 undeclared identifier
#version 110

uniform sampler2D normalBumpMap;
varying vec2 texCoord;

void main()
{
    vec3 N = normalize(texture2D(normalBumpMap, texCoord).rgb * 2.0 - 1.0);
    float diffuse = max(dot(N, lightDir), 0.0);
    gl_FragColor = vec4(diffuse);
}
