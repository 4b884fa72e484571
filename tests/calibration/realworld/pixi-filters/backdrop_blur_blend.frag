// source: pixi-filters@6.1.5 lib/backdrop-blur/backdrop-blur-blend2.mjs (the exported GLSL string, JSON-unescaped)
// license: MIT
// verbatim: lines 7-25
// backdrop blur: blend the blurred backdrop under the sprite.
// wrapper: #version 330 (PixiJS compiles these GLSL ES 3.00 filter sources with #version 300 es)
#version 330
precision highp float;
in vec2 vTextureCoord;
out vec4 finalColor;

uniform sampler2D uTexture;
uniform sampler2D uBackground;

void main(void){
    vec4 front = texture(uTexture, vTextureCoord);
    vec4 back = texture(uBackground, vTextureCoord);

    if (front.a == 0.0) {
        discard;
    }
    
    vec3 color = mix(back.rgb, front.rgb / front.a, front.a);

    finalColor = vec4(color, 1.0);
}
