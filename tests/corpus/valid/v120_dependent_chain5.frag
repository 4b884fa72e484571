// Five texture fetches, each addressed by the previous result: a 4th-order dependent read
// (ps_2_0 allows 3rd order at most).
#version 120

uniform sampler2D indirectionMap;
uniform sampler2D colorMap;

varying vec2 texCoord;

vec2 follow(vec2 uv)
{
    return texture2D(indirectionMap, uv).xy;
}

void main()
{
    vec2 uv = follow(texCoord);
    uv = follow(uv);
    uv = follow(uv);
    uv = follow(uv);
    gl_FragColor = texture2D(colorMap, uv);
}
