// Reinhard tone mapping with a luminance histogram bucket written as an unsigned integer
// computation (uint, bit shifts), GLSL 1.30.
#version 130

uniform sampler2D colorMap;
uniform float whitePoint;
uniform uint bucketCount;

in vec2 texCoord;
out vec4 fragColor;

float luminance(vec3 c)
{
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

void main()
{
    vec3 hdr = texture(colorMap, texCoord).rgb;
    float lum = luminance(hdr);
    float mapped = lum * (1.0 + lum / (whitePoint * whitePoint)) / (1.0 + lum);
    uint bucket = min(uint(mapped * float(bucketCount)), bucketCount - 1u);
    float marker = float((bucket >> 1u) & 1u);
    vec3 ldr = hdr * (mapped / max(lum, 1e-4));
    fragColor = vec4(ldr, marker);
}
