// Per-pixel Phong lighting with a helper that returns two terms through out parameters.
#version 110

uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float shininess;
uniform float ambient;

varying vec3 worldPosition;
varying vec3 worldNormal;
varying vec3 eyePosition;

void phong(vec3 N, vec3 L, vec3 V, out float diffuse, out float specular)
{
    vec3 R = reflect(-L, N);
    diffuse = max(dot(N, L), 0.0);
    specular = diffuse > 0.0 ? pow(max(dot(R, V), 0.0), shininess) : 0.0;
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(lightPosition - worldPosition);
    vec3 V = normalize(eyePosition - worldPosition);
    float diffuse;
    float specular;
    phong(N, L, V, diffuse, specular);
    vec3 color = materialDiffuse * (ambient + diffuse * lightColor) + materialSpecular * specular * lightColor;
    gl_FragColor = vec4(color, 1.0);
}
