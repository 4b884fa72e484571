// source: pixi.js@8.23.0 lib/rendering/high-shader/defaultProgramTemplate.mjs (fragmentGlTemplate) with shader bits colorBitGl, generateTextureBatchBitGl(16), roundPixelsBitGl
// license: MIT
// verbatim: lines 9-15, lines 20-25, lines 106-110
// default batch shader: 16-texture batch selected by an if/else chain on vTextureId.
// wrapper: #version 330 (PixiJS compiles its GLSL ES 3.00 sources with #version 300 es)
// composed as compileHighShaderGlProgram does: each {{header}}/{{start}}/{{main}}/{{end}} of the template replaced by the bits' fragment parts in bit order
// generateTextureBatchBitGl(16) parts are generated text (reproduced from lib/rendering/high-shader/shader-bits/generateTextureBatchBit.mjs), not verbatim
#version 330


    in vec4 vColor;
    in vec2 vUV;

    out vec4 finalColor;


            uniform sampler2D uTextures[16];
            in float vTextureId;
        

    void main(void) {


        vec4 outColor;


                if(vTextureId < 0.5)
{
	outColor = texture(uTextures[0], vUV);
}
else
if(vTextureId < 1.5)
{
	outColor = texture(uTextures[1], vUV);
}
else
if(vTextureId < 2.5)
{
	outColor = texture(uTextures[2], vUV);
}
else
if(vTextureId < 3.5)
{
	outColor = texture(uTextures[3], vUV);
}
else
if(vTextureId < 4.5)
{
	outColor = texture(uTextures[4], vUV);
}
else
if(vTextureId < 5.5)
{
	outColor = texture(uTextures[5], vUV);
}
else
if(vTextureId < 6.5)
{
	outColor = texture(uTextures[6], vUV);
}
else
if(vTextureId < 7.5)
{
	outColor = texture(uTextures[7], vUV);
}
else
if(vTextureId < 8.5)
{
	outColor = texture(uTextures[8], vUV);
}
else
if(vTextureId < 9.5)
{
	outColor = texture(uTextures[9], vUV);
}
else
if(vTextureId < 10.5)
{
	outColor = texture(uTextures[10], vUV);
}
else
if(vTextureId < 11.5)
{
	outColor = texture(uTextures[11], vUV);
}
else
if(vTextureId < 12.5)
{
	outColor = texture(uTextures[12], vUV);
}
else
if(vTextureId < 13.5)
{
	outColor = texture(uTextures[13], vUV);
}
else
if(vTextureId < 14.5)
{
	outColor = texture(uTextures[14], vUV);
}
else
{
	outColor = texture(uTextures[15], vUV);
}
            

        finalColor = outColor * vColor;

    }
