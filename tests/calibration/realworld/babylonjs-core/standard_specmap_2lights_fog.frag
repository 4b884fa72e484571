// source: @babylonjs/core@9.37.1 Shaders/default.fragment.js (defaultPixelShader)
// license: Apache-2.0
// verbatim: lines 32-3758
// StandardMaterial: diffuse + specular textures, directional + point light, fog (mode from the vFogInfos uniform).
// wrapper: #version 330 (Babylon's WebGL2 path emits #version 300 es); Babylon's WebGL2 text rewrites (varying -> in, texture2D -> texture, gl_FragColor -> glFragColor) done with #defines, the defines the post-process/material passes
// defines: DIFFUSE, DIFFUSEDIRECTUV 0, SPECULAR, SPECULARDIRECTUV 0, UV1, MAINUV1, NORMAL, SPECULARTERM, FOG, LIGHT0, DIRLIGHT0, LIGHT1, POINTLIGHT1
// #include<> inlined verbatim as Babylon's ShaderProcessor resolves them (Shaders/ShadersInclude/): defaultFragmentDeclaration, decalFragmentDeclaration, prePassDeclaration, objectIdFunctions, oitDeclaration, mainUVVaryingDeclaration, helperFunctions, lightFragmentDeclaration, lightsFragmentFunctions, ltcHelperFunctions, clusteredLightingFunctions, shadowsFragmentFunctions, samplerFragmentDeclaration, fresnelFunction, reflectionFunction, imageProcessingDeclaration, imageProcessingFunctions, textureRepetitionFunctions, bumpFragmentMainFunctions, bumpFragmentFunctions, clipPlaneFragmentDeclaration, logDepthDeclaration, fogFragmentDeclaration, clipPlaneFragment, bumpFragment, decalFragment, defaultFragmentAlpha, depthPrePass, lightFragment, logDepthFragment, fogFragment, oitFragment
// include repetition [0..maxSimultaneousLights] expanded with maxSimultaneousLights = 4 (the default)
#version 330
#define WEBGL2
#define varying in
out vec4 glFragColor;
#define gl_FragColor glFragColor
#define texture2D texture
#define textureCube texture
#define texture2DLodEXT textureLod
#define textureCubeLodEXT textureLod
precision highp float;
#define DIFFUSE
#define DIFFUSEDIRECTUV 0
#define SPECULAR
#define SPECULARDIRECTUV 0
#define UV1
#define MAINUV1
#define NORMAL
#define SPECULARTERM
#define FOG
#define LIGHT0
#define DIRLIGHT0
#define LIGHT1
#define POINTLIGHT1
#define CUSTOM_FRAGMENT_EXTENSION
uniform vec4 vEyePosition;uniform vec4 vDiffuseColor;uniform vec4 vSpecularColor;uniform vec3 vEmissiveColor;uniform vec3 vAmbientColor;uniform float visibility;
#ifdef DIFFUSE
uniform vec2 vDiffuseInfos;
#endif
#ifdef AMBIENT
uniform vec2 vAmbientInfos;
#endif
#ifdef OPACITY 
uniform vec2 vOpacityInfos;
#endif
#ifdef EMISSIVE
uniform vec2 vEmissiveInfos;
#endif
#ifdef LIGHTMAP
uniform vec2 vLightmapInfos;
#endif
#ifdef BUMP
uniform vec3 vBumpInfos;uniform vec2 vTangentSpaceParams;
#endif
#ifdef ALPHATEST
uniform float alphaCutOff;
#endif
#if defined(REFLECTIONMAP_SPHERICAL) || defined(REFLECTIONMAP_PROJECTION) || defined(REFRACTION) || defined(PREPASS)
uniform mat4 view;
#endif
#ifdef REFRACTION
uniform vec4 vRefractionInfos;
#ifndef REFRACTIONMAP_3D
uniform mat4 refractionMatrix;
#endif
#ifdef REFRACTIONFRESNEL
uniform vec4 refractionLeftColor;uniform vec4 refractionRightColor;
#endif
#if defined(USE_LOCAL_REFRACTIONMAP_CUBIC) && defined(REFRACTIONMAP_3D)
uniform vec3 vRefractionPosition;uniform vec3 vRefractionSize; 
#endif
#endif
#if defined(SPECULAR) && defined(SPECULARTERM)
uniform vec2 vSpecularInfos;
#endif
#ifdef DIFFUSEFRESNEL
uniform vec4 diffuseLeftColor;uniform vec4 diffuseRightColor;
#endif
#ifdef OPACITYFRESNEL
uniform vec4 opacityParts;
#endif
#ifdef EMISSIVEFRESNEL
uniform vec4 emissiveLeftColor;uniform vec4 emissiveRightColor;
#endif
#if defined(REFLECTION) || (defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED))
uniform vec2 vReflectionInfos;
#if defined(REFLECTIONMAP_PLANAR) || defined(REFLECTIONMAP_CUBIC) || defined(REFLECTIONMAP_PROJECTION) || defined(REFLECTIONMAP_EQUIRECTANGULAR) || defined(REFLECTIONMAP_SPHERICAL) || defined(REFLECTIONMAP_SKYBOX)
uniform mat4 reflectionMatrix;
#endif
#ifndef REFLECTIONMAP_SKYBOX
#if defined(USE_LOCAL_REFLECTIONMAP_CUBIC) && defined(REFLECTIONMAP_CUBIC)
uniform vec3 vReflectionPosition;uniform vec3 vReflectionSize; 
#endif
#endif
#ifdef REFLECTIONFRESNEL
uniform vec4 reflectionLeftColor;uniform vec4 reflectionRightColor;
#endif
#endif
#ifdef DETAIL
uniform vec4 vDetailInfos;
#endif
#ifdef DECAL
uniform vec4 vDecalInfos;
#endif

#if TEXTURE_REPETITION_MODE>0
uniform vec4 vTextureRepetitionHexTilingParams;
#endif
#define ADDITIONAL_FRAGMENT_DECLARATION

#if defined(BUMP) || !defined(NORMAL)
#extension GL_OES_standard_derivatives : enable
#endif
#ifdef PREPASS
#extension GL_EXT_draw_buffers : require
#ifdef PREPASS_MESH_BLEND_TAG
#if SCENE_MRT_COUNT>0
#if PREPASS_MESH_BLEND_TAG_INDEX==0
layout(location=0) out highp uvec4 meshBlendTagOutput;
#else
layout(location=0) out highp vec4 glFragData0;
#endif
#endif
#if SCENE_MRT_COUNT>1
#if PREPASS_MESH_BLEND_TAG_INDEX==1
layout(location=1) out highp uvec4 meshBlendTagOutput;
#else
layout(location=1) out highp vec4 glFragData1;
#endif
#endif
#if SCENE_MRT_COUNT>2
#if PREPASS_MESH_BLEND_TAG_INDEX==2
layout(location=2) out highp uvec4 meshBlendTagOutput;
#else
layout(location=2) out highp vec4 glFragData2;
#endif
#endif
#if SCENE_MRT_COUNT>3
#if PREPASS_MESH_BLEND_TAG_INDEX==3
layout(location=3) out highp uvec4 meshBlendTagOutput;
#else
layout(location=3) out highp vec4 glFragData3;
#endif
#endif
#if SCENE_MRT_COUNT>4
#if PREPASS_MESH_BLEND_TAG_INDEX==4
layout(location=4) out highp uvec4 meshBlendTagOutput;
#else
layout(location=4) out highp vec4 glFragData4;
#endif
#endif
#if SCENE_MRT_COUNT>5
#if PREPASS_MESH_BLEND_TAG_INDEX==5
layout(location=5) out highp uvec4 meshBlendTagOutput;
#else
layout(location=5) out highp vec4 glFragData5;
#endif
#endif
#if SCENE_MRT_COUNT>6
#if PREPASS_MESH_BLEND_TAG_INDEX==6
layout(location=6) out highp uvec4 meshBlendTagOutput;
#else
layout(location=6) out highp vec4 glFragData6;
#endif
#endif
#if SCENE_MRT_COUNT>7
#if PREPASS_MESH_BLEND_TAG_INDEX==7
layout(location=7) out highp uvec4 meshBlendTagOutput;
#else
layout(location=7) out highp vec4 glFragData7;
#endif
#endif
void writeGeometryFragmentOutput(highp int index,highp vec4 value) {
#if SCENE_MRT_COUNT>0 && PREPASS_MESH_BLEND_TAG_INDEX != 0
if (index==0) { glFragData0=value; }
#endif
#if SCENE_MRT_COUNT>1 && PREPASS_MESH_BLEND_TAG_INDEX != 1
if (index==1) { glFragData1=value; }
#endif
#if SCENE_MRT_COUNT>2 && PREPASS_MESH_BLEND_TAG_INDEX != 2
if (index==2) { glFragData2=value; }
#endif
#if SCENE_MRT_COUNT>3 && PREPASS_MESH_BLEND_TAG_INDEX != 3
if (index==3) { glFragData3=value; }
#endif
#if SCENE_MRT_COUNT>4 && PREPASS_MESH_BLEND_TAG_INDEX != 4
if (index==4) { glFragData4=value; }
#endif
#if SCENE_MRT_COUNT>5 && PREPASS_MESH_BLEND_TAG_INDEX != 5
if (index==5) { glFragData5=value; }
#endif
#if SCENE_MRT_COUNT>6 && PREPASS_MESH_BLEND_TAG_INDEX != 6
if (index==6) { glFragData6=value; }
#endif
#if SCENE_MRT_COUNT>7 && PREPASS_MESH_BLEND_TAG_INDEX != 7
if (index==7) { glFragData7=value; }
#endif
}
#define WRITE_GEOMETRY_FRAGMENT_OUTPUT(INDEX,VALUE) writeGeometryFragmentOutput(INDEX,VALUE)
#else
layout(location=0) out highp vec4 glFragData[SCENE_MRT_COUNT];
#define WRITE_GEOMETRY_FRAGMENT_OUTPUT(INDEX,VALUE) gl_FragData[INDEX]=VALUE
#endif
highp vec4 gl_FragColor;
#ifndef PREPASS_CUSTOM_VARYINGS
#ifdef PREPASS_LOCAL_POSITION
varying highp vec3 vPosition;
#endif
#ifdef PREPASS_DEPTH
varying highp vec3 vViewPos;
#endif
#ifdef PREPASS_NORMALIZED_VIEW_DEPTH
varying highp float vNormViewDepth;
#endif
#if (defined(PREPASS_VELOCITY) || defined(PREPASS_VELOCITY_LINEAR)) && !defined(PREPASS_VELOCITY_ZERO)
varying highp vec4 vCurrentPosition;varying highp vec4 vPreviousPosition;
#endif
#endif
#ifdef PREPASS_OBJECT_ID
uniform highp float objectId;
highp vec4 encodeObjectId(highp float objectId) {
#ifdef PREPASS_OBJECT_ID_R8
return vec4(objectId/255.0,0.0,0.0,1.0);
#else
highp float id=floor(objectId);highp vec3 encodedId=vec3(
floor(mod(id,16777216.0)/65536.0),
floor(mod(id,65536.0)/256.0),
mod(id,256.0)
)/255.0;return vec4(encodedId,step(0.5,id));
#endif
}

#endif
#ifdef PREPASS_MESH_BLEND_TAG
uniform highp int meshBlendTag;
#endif
#endif

#ifdef ORDER_INDEPENDENT_TRANSPARENCY
#extension GL_EXT_draw_buffers : require
layout(location=0) out vec2 depth; 
layout(location=1) out vec4 frontColor;layout(location=2) out vec4 backColor;
#define MAX_DEPTH 99999.0
highp vec4 gl_FragColor;uniform highp sampler2D oitDepthSampler;uniform sampler2D oitFrontColorSampler;
#endif

#define CUSTOM_FRAGMENT_BEGIN
#ifdef LOGARITHMICDEPTH
#extension GL_EXT_frag_depth : enable
#endif
varying vec3 vPositionW;
#ifdef NORMAL
varying vec3 vNormalW;
#endif
#if defined(VERTEXCOLOR) || defined(INSTANCESCOLOR) && defined(INSTANCES)
varying vec4 vColor;
#endif
#if defined(CLUSTLIGHT_BATCH) && CLUSTLIGHT_BATCH>0
varying float vViewDepth;
#endif
#ifdef MAINUV1
varying vec2 vMainUV1;
#endif

#ifdef MAINUV2
varying vec2 vMainUV2;
#endif

#ifdef MAINUV3
varying vec2 vMainUV3;
#endif

#ifdef MAINUV4
varying vec2 vMainUV4;
#endif

#ifdef MAINUV5
varying vec2 vMainUV5;
#endif

#ifdef MAINUV6
varying vec2 vMainUV6;
#endif


const float PI=3.1415926535897932384626433832795;const float TWO_PI=6.283185307179586;const float HALF_PI=1.5707963267948966;const float RECIPROCAL_PI=0.3183098861837907;const float RECIPROCAL_PI2=0.15915494309189535;const float RECIPROCAL_PI4=0.07957747154594767;const float HALF_MIN=5.96046448e-08; 
const float LinearEncodePowerApprox=2.2;const float GammaEncodePowerApprox=1.0/LinearEncodePowerApprox;const vec3 LuminanceEncodeApprox=vec3(0.2126,0.7152,0.0722);const float Epsilon=0.0000001;
#define saturate(x) clamp(x,0.0,1.0)
#define absEps(x) abs(x)+Epsilon
#define maxEps(x) max(x,Epsilon)
#define saturateEps(x) clamp(x,Epsilon,1.0)
mat3 transposeMat3(mat3 inMatrix) {vec3 i0=inMatrix[0];vec3 i1=inMatrix[1];vec3 i2=inMatrix[2];mat3 outMatrix=mat3(
vec3(i0.x,i1.x,i2.x),
vec3(i0.y,i1.y,i2.y),
vec3(i0.z,i1.z,i2.z)
);return outMatrix;}
mat3 inverseMat3(mat3 inMatrix) {float a00=inMatrix[0][0],a01=inMatrix[0][1],a02=inMatrix[0][2];float a10=inMatrix[1][0],a11=inMatrix[1][1],a12=inMatrix[1][2];float a20=inMatrix[2][0],a21=inMatrix[2][1],a22=inMatrix[2][2];float b01=a22*a11-a12*a21;float b11=-a22*a10+a12*a20;float b21=a21*a10-a11*a20;float det=a00*b01+a01*b11+a02*b21;return mat3(b01,(-a22*a01+a02*a21),(a12*a01-a02*a11),
b11,(a22*a00-a02*a20),(-a12*a00+a02*a10),
b21,(-a21*a00+a01*a20),(a11*a00-a01*a10))/det;}
#if USE_EXACT_SRGB_CONVERSIONS
vec3 toLinearSpaceExact(vec3 color)
{vec3 nearZeroSection=0.0773993808*color;vec3 remainingSection=pow(0.947867299*(color+vec3(0.055)),vec3(2.4));
#if defined(WEBGL2) || defined(WEBGPU) || defined(NATIVE)
return mix(remainingSection,nearZeroSection,lessThanEqual(color,vec3(0.04045)));
#else
return
vec3(
color.r<=0.04045 ? nearZeroSection.r : remainingSection.r,
color.g<=0.04045 ? nearZeroSection.g : remainingSection.g,
color.b<=0.04045 ? nearZeroSection.b : remainingSection.b);
#endif
}
vec3 toGammaSpaceExact(vec3 color)
{vec3 nearZeroSection=12.92*color;vec3 remainingSection=1.055*pow(color,vec3(0.41666))-vec3(0.055);
#if defined(WEBGL2) || defined(WEBGPU) || defined(NATIVE)
return mix(remainingSection,nearZeroSection,lessThanEqual(color,vec3(0.0031308)));
#else
return
vec3(
color.r<=0.0031308 ? nearZeroSection.r : remainingSection.r,
color.g<=0.0031308 ? nearZeroSection.g : remainingSection.g,
color.b<=0.0031308 ? nearZeroSection.b : remainingSection.b);
#endif
}
#endif
float toLinearSpace(float color)
{
#if USE_EXACT_SRGB_CONVERSIONS
float nearZeroSection=0.0773993808*color;float remainingSection=pow(0.947867299*(color+0.055),2.4);return color<=0.04045 ? nearZeroSection : remainingSection;
#else
return pow(color,LinearEncodePowerApprox);
#endif
}
vec3 toLinearSpace(vec3 color)
{
#if USE_EXACT_SRGB_CONVERSIONS
return toLinearSpaceExact(color);
#else
return pow(color,vec3(LinearEncodePowerApprox));
#endif
}
vec4 toLinearSpace(vec4 color)
{
#if USE_EXACT_SRGB_CONVERSIONS
return vec4(toLinearSpaceExact(color.rgb),color.a);
#else
return vec4(pow(color.rgb,vec3(LinearEncodePowerApprox)),color.a);
#endif
}
float toGammaSpace(float color)
{
#if USE_EXACT_SRGB_CONVERSIONS
float nearZeroSection=12.92*color;float remainingSection=1.055*pow(color,0.41666)-0.055;return color<=0.0031308 ? nearZeroSection : remainingSection;
#else
return pow(color,GammaEncodePowerApprox);
#endif
}
vec3 toGammaSpace(vec3 color)
{
#if USE_EXACT_SRGB_CONVERSIONS
return toGammaSpaceExact(color);
#else
return pow(color,vec3(GammaEncodePowerApprox));
#endif
}
vec4 toGammaSpace(vec4 color)
{
#if USE_EXACT_SRGB_CONVERSIONS
return vec4(toGammaSpaceExact(color.rgb),color.a);
#else
return vec4(pow(color.rgb,vec3(GammaEncodePowerApprox)),color.a);
#endif
}
float square(float value)
{return value*value;}
vec3 square(vec3 value)
{return value*value;}
float pow5(float value) {float sq=value*value;return sq*sq*value;}
vec3 double_refract(vec3 I,vec3 N,float eta) {vec3 Tfront=refract(I,N,1.0/eta);vec3 Nback=normalize(reflect(N,Tfront));return refract(Tfront,-Nback,eta);}
float getLuminanceUnclamped(vec3 color)
{return dot(color,LuminanceEncodeApprox);}
float getLuminance(vec3 color)
{return saturate(getLuminanceUnclamped(color));}
float getRand(vec2 seed) {return fract(sin(dot(seed.xy ,vec2(12.9898,78.233)))*43758.5453);}
float dither(vec2 seed,float varianceAmount) {float rand=getRand(seed);float normVariance=varianceAmount/255.0;float dither=mix(-normVariance,normVariance,rand);return dither;}
const float rgbdMaxRange=255.;vec4 toRGBD(vec3 color) {float maxRGB=maxEps(max(color.r,max(color.g,color.b)));float D =max(rgbdMaxRange/maxRGB,1.);D =saturate(floor(D)/255.);vec3 rgb=color.rgb*D;rgb=toGammaSpace(rgb);return vec4(saturate(rgb),D);}
vec3 fromRGBD(vec4 rgbd) {rgbd.rgb=toLinearSpace(rgbd.rgb);return rgbd.rgb/rgbd.a;}
vec3 parallaxCorrectNormal( vec3 vertexPos,vec3 origVec,vec3 cubeSize,vec3 cubePos ) {vec3 invOrigVec=vec3(1.)/origVec;vec3 halfSize=cubeSize*0.5;vec3 intersecAtMaxPlane=(cubePos+halfSize-vertexPos)*invOrigVec;vec3 intersecAtMinPlane=(cubePos-halfSize-vertexPos)*invOrigVec;vec3 largestIntersec=max(intersecAtMaxPlane,intersecAtMinPlane);float distance=min(min(largestIntersec.x,largestIntersec.y),largestIntersec.z);vec3 intersectPositionWS=vertexPos+origVec*distance;return intersectPositionWS-cubePos;}
vec3 equirectangularToCubemapDirection(vec2 uv) {float longitude=uv.x*TWO_PI-PI;float latitude=HALF_PI-uv.y*PI;vec3 direction;direction.x=cos(latitude)*sin(longitude);direction.y=sin(latitude);direction.z=cos(latitude)*cos(longitude);return direction;}
float sqrtClamped(float value) {return sqrt(max(value,0.));}
float avg(vec3 value) {return dot(value,vec3(0.333333333));}
#if defined(WEBGL2) || defined(WEBGPU) || defined(NATIVE)
precision highp int;uint extractBits(uint value,int offset,int width) {return (value>>offset) & ((1u<<width)-1u);}
int onlyBitPosition(uint value) {return (floatBitsToInt(float(value))>>23)-0x7f;}
vec3 singleScatterToMultiScatterAlbedo(vec3 rho_ss) {vec3 s=sqrt(max(vec3(1.0)-rho_ss,vec3(0.0)));return (vec3(1.0)-s)*(vec3(1.0)-vec3(0.139)*s)/(vec3(1.0)+vec3(1.17)*s);}
vec3 multiScatterToSingleScatterAlbedo(vec3 rho_ms) {vec3 s=4.09712+4.20863*rho_ms-sqrt(9.59217+41.6808*rho_ms+17.7126*rho_ms*rho_ms);s=mix(s,vec3(1.0),vec3(lessThanEqual(rho_ms,vec3(0.0))));return 1.0-s*s;}
vec3 multiScatterToSingleScatterAlbedo(vec3 rho_ms,float aniso) {vec3 s=4.09712+4.20863*rho_ms-sqrt(9.59217+41.6808*rho_ms+17.7126*rho_ms*rho_ms);s=mix(s,vec3(1.0),vec3(lessThanEqual(rho_ms,vec3(0.0))));return (1.0-s*s)/maxEps(1.0-aniso*s*s);}
float min3(vec3 v) {return min(v.x,min(v.y,v.z));}
float max3(vec3 v) {return max(v.x,max(v.y,v.z));}
float uint2float(uint i) {return uintBitsToFloat(0x3F800000u | (i>>9u))-1.0;}
vec2 plasticSequence(const uint rstate) {return vec2(uint2float(rstate*3242174889u),
uint2float(rstate*2447445414u));}
#endif

#ifdef LIGHT0
uniform vec4 vLightData0;uniform vec4 vLightDiffuse0;
#ifdef SPECULARTERM
uniform vec4 vLightSpecular0;
#else
vec4 vLightSpecular0=vec4(0.);
#endif
#ifdef SHADOW0
#ifdef SHADOWCSM0
uniform mat4 lightMatrix0[SHADOWCSMNUM_CASCADES0];uniform float viewFrustumZ0[SHADOWCSMNUM_CASCADES0];uniform float frustumLengths0[SHADOWCSMNUM_CASCADES0];uniform float cascadeBlendFactor0;varying vec4 vPositionFromLight0[SHADOWCSMNUM_CASCADES0];varying float vDepthMetric0[SHADOWCSMNUM_CASCADES0];varying vec4 vPositionFromCamera0;
#if defined(SHADOWPCSS0)
uniform highp sampler2DArrayShadow shadowTexture0;uniform highp sampler2DArray depthTexture0;uniform vec2 lightSizeUVCorrection0[SHADOWCSMNUM_CASCADES0];uniform float depthCorrection0[SHADOWCSMNUM_CASCADES0];uniform float penumbraDarkness0;
#elif defined(SHADOWPCF0)
uniform highp sampler2DArrayShadow shadowTexture0;
#else
uniform highp sampler2DArray shadowTexture0;
#endif
#ifdef SHADOWCSMDEBUG0
const vec3 vCascadeColorsMultiplier0[8]=vec3[8]
(
vec3 ( 1.5,0.0,0.0 ),
vec3 ( 0.0,1.5,0.0 ),
vec3 ( 0.0,0.0,5.5 ),
vec3 ( 1.5,0.0,5.5 ),
vec3 ( 1.5,1.5,0.0 ),
vec3 ( 1.0,1.0,1.0 ),
vec3 ( 0.0,1.0,5.5 ),
vec3 ( 0.5,3.5,0.75 )
);vec3 shadowDebug0;
#endif
#ifdef SHADOWCSMUSESHADOWMAXZ0
int index0=-1;
#else
int index0=SHADOWCSMNUM_CASCADES0-1;
#endif
float diff0=0.;
#elif defined(SHADOWCUBE0)
uniform samplerCube shadowTexture0;
#else
varying vec4 vPositionFromLight0;varying float vDepthMetric0;
#if defined(SHADOWPCSS0)
uniform highp sampler2DShadow shadowTexture0;uniform highp sampler2D depthTexture0;
#elif defined(SHADOWPCF0)
uniform highp sampler2DShadow shadowTexture0;
#else
uniform sampler2D shadowTexture0;
#endif
uniform mat4 lightMatrix0;
#endif
uniform vec4 shadowsInfo0;uniform vec2 depthValues0;
#endif
#ifdef SPOTLIGHT0
uniform vec4 vLightDirection0;uniform vec4 vLightFalloff0;
#elif defined(POINTLIGHT0)
uniform vec4 vLightFalloff0;
#elif defined(HEMILIGHT0)
uniform vec3 vLightGround0;
#endif
#ifdef AREALIGHT0
uniform vec4 vLightWidth0;uniform vec4 vLightHeight0;
#ifdef RECTAREALIGHTEMISSIONTEXTURE0
uniform sampler2D rectAreaLightEmissionTexture0;
#endif
#endif
#ifdef IESLIGHTTEXTURE0
uniform sampler2D iesLightTexture0;
#endif
#ifdef PROJECTEDLIGHTTEXTURE0
uniform mat4 textureProjectionMatrix0;uniform sampler2D projectionLightTexture0;
#endif
#ifdef CLUSTLIGHT0
uniform vec2 vSliceData0;uniform vec2 vSliceRanges0[CLUSTLIGHT_SLICES];uniform sampler2D lightDataTexture0;uniform highp sampler2D tileMaskTexture0;
#endif
#endif

#ifdef LIGHT1
uniform vec4 vLightData1;uniform vec4 vLightDiffuse1;
#ifdef SPECULARTERM
uniform vec4 vLightSpecular1;
#else
vec4 vLightSpecular1=vec4(0.);
#endif
#ifdef SHADOW1
#ifdef SHADOWCSM1
uniform mat4 lightMatrix1[SHADOWCSMNUM_CASCADES1];uniform float viewFrustumZ1[SHADOWCSMNUM_CASCADES1];uniform float frustumLengths1[SHADOWCSMNUM_CASCADES1];uniform float cascadeBlendFactor1;varying vec4 vPositionFromLight1[SHADOWCSMNUM_CASCADES1];varying float vDepthMetric1[SHADOWCSMNUM_CASCADES1];varying vec4 vPositionFromCamera1;
#if defined(SHADOWPCSS1)
uniform highp sampler2DArrayShadow shadowTexture1;uniform highp sampler2DArray depthTexture1;uniform vec2 lightSizeUVCorrection1[SHADOWCSMNUM_CASCADES1];uniform float depthCorrection1[SHADOWCSMNUM_CASCADES1];uniform float penumbraDarkness1;
#elif defined(SHADOWPCF1)
uniform highp sampler2DArrayShadow shadowTexture1;
#else
uniform highp sampler2DArray shadowTexture1;
#endif
#ifdef SHADOWCSMDEBUG1
const vec3 vCascadeColorsMultiplier1[8]=vec3[8]
(
vec3 ( 1.5,0.0,0.0 ),
vec3 ( 0.0,1.5,0.0 ),
vec3 ( 0.0,0.0,5.5 ),
vec3 ( 1.5,0.0,5.5 ),
vec3 ( 1.5,1.5,0.0 ),
vec3 ( 1.0,1.0,1.0 ),
vec3 ( 0.0,1.0,5.5 ),
vec3 ( 0.5,3.5,0.75 )
);vec3 shadowDebug1;
#endif
#ifdef SHADOWCSMUSESHADOWMAXZ1
int index1=-1;
#else
int index1=SHADOWCSMNUM_CASCADES1-1;
#endif
float diff1=0.;
#elif defined(SHADOWCUBE1)
uniform samplerCube shadowTexture1;
#else
varying vec4 vPositionFromLight1;varying float vDepthMetric1;
#if defined(SHADOWPCSS1)
uniform highp sampler2DShadow shadowTexture1;uniform highp sampler2D depthTexture1;
#elif defined(SHADOWPCF1)
uniform highp sampler2DShadow shadowTexture1;
#else
uniform sampler2D shadowTexture1;
#endif
uniform mat4 lightMatrix1;
#endif
uniform vec4 shadowsInfo1;uniform vec2 depthValues1;
#endif
#ifdef SPOTLIGHT1
uniform vec4 vLightDirection1;uniform vec4 vLightFalloff1;
#elif defined(POINTLIGHT1)
uniform vec4 vLightFalloff1;
#elif defined(HEMILIGHT1)
uniform vec3 vLightGround1;
#endif
#ifdef AREALIGHT1
uniform vec4 vLightWidth1;uniform vec4 vLightHeight1;
#ifdef RECTAREALIGHTEMISSIONTEXTURE1
uniform sampler2D rectAreaLightEmissionTexture1;
#endif
#endif
#ifdef IESLIGHTTEXTURE1
uniform sampler2D iesLightTexture1;
#endif
#ifdef PROJECTEDLIGHTTEXTURE1
uniform mat4 textureProjectionMatrix1;uniform sampler2D projectionLightTexture1;
#endif
#ifdef CLUSTLIGHT1
uniform vec2 vSliceData1;uniform vec2 vSliceRanges1[CLUSTLIGHT_SLICES];uniform sampler2D lightDataTexture1;uniform highp sampler2D tileMaskTexture1;
#endif
#endif

#ifdef LIGHT2
uniform vec4 vLightData2;uniform vec4 vLightDiffuse2;
#ifdef SPECULARTERM
uniform vec4 vLightSpecular2;
#else
vec4 vLightSpecular2=vec4(0.);
#endif
#ifdef SHADOW2
#ifdef SHADOWCSM2
uniform mat4 lightMatrix2[SHADOWCSMNUM_CASCADES2];uniform float viewFrustumZ2[SHADOWCSMNUM_CASCADES2];uniform float frustumLengths2[SHADOWCSMNUM_CASCADES2];uniform float cascadeBlendFactor2;varying vec4 vPositionFromLight2[SHADOWCSMNUM_CASCADES2];varying float vDepthMetric2[SHADOWCSMNUM_CASCADES2];varying vec4 vPositionFromCamera2;
#if defined(SHADOWPCSS2)
uniform highp sampler2DArrayShadow shadowTexture2;uniform highp sampler2DArray depthTexture2;uniform vec2 lightSizeUVCorrection2[SHADOWCSMNUM_CASCADES2];uniform float depthCorrection2[SHADOWCSMNUM_CASCADES2];uniform float penumbraDarkness2;
#elif defined(SHADOWPCF2)
uniform highp sampler2DArrayShadow shadowTexture2;
#else
uniform highp sampler2DArray shadowTexture2;
#endif
#ifdef SHADOWCSMDEBUG2
const vec3 vCascadeColorsMultiplier2[8]=vec3[8]
(
vec3 ( 1.5,0.0,0.0 ),
vec3 ( 0.0,1.5,0.0 ),
vec3 ( 0.0,0.0,5.5 ),
vec3 ( 1.5,0.0,5.5 ),
vec3 ( 1.5,1.5,0.0 ),
vec3 ( 1.0,1.0,1.0 ),
vec3 ( 0.0,1.0,5.5 ),
vec3 ( 0.5,3.5,0.75 )
);vec3 shadowDebug2;
#endif
#ifdef SHADOWCSMUSESHADOWMAXZ2
int index2=-1;
#else
int index2=SHADOWCSMNUM_CASCADES2-1;
#endif
float diff2=0.;
#elif defined(SHADOWCUBE2)
uniform samplerCube shadowTexture2;
#else
varying vec4 vPositionFromLight2;varying float vDepthMetric2;
#if defined(SHADOWPCSS2)
uniform highp sampler2DShadow shadowTexture2;uniform highp sampler2D depthTexture2;
#elif defined(SHADOWPCF2)
uniform highp sampler2DShadow shadowTexture2;
#else
uniform sampler2D shadowTexture2;
#endif
uniform mat4 lightMatrix2;
#endif
uniform vec4 shadowsInfo2;uniform vec2 depthValues2;
#endif
#ifdef SPOTLIGHT2
uniform vec4 vLightDirection2;uniform vec4 vLightFalloff2;
#elif defined(POINTLIGHT2)
uniform vec4 vLightFalloff2;
#elif defined(HEMILIGHT2)
uniform vec3 vLightGround2;
#endif
#ifdef AREALIGHT2
uniform vec4 vLightWidth2;uniform vec4 vLightHeight2;
#ifdef RECTAREALIGHTEMISSIONTEXTURE2
uniform sampler2D rectAreaLightEmissionTexture2;
#endif
#endif
#ifdef IESLIGHTTEXTURE2
uniform sampler2D iesLightTexture2;
#endif
#ifdef PROJECTEDLIGHTTEXTURE2
uniform mat4 textureProjectionMatrix2;uniform sampler2D projectionLightTexture2;
#endif
#ifdef CLUSTLIGHT2
uniform vec2 vSliceData2;uniform vec2 vSliceRanges2[CLUSTLIGHT_SLICES];uniform sampler2D lightDataTexture2;uniform highp sampler2D tileMaskTexture2;
#endif
#endif

#ifdef LIGHT3
uniform vec4 vLightData3;uniform vec4 vLightDiffuse3;
#ifdef SPECULARTERM
uniform vec4 vLightSpecular3;
#else
vec4 vLightSpecular3=vec4(0.);
#endif
#ifdef SHADOW3
#ifdef SHADOWCSM3
uniform mat4 lightMatrix3[SHADOWCSMNUM_CASCADES3];uniform float viewFrustumZ3[SHADOWCSMNUM_CASCADES3];uniform float frustumLengths3[SHADOWCSMNUM_CASCADES3];uniform float cascadeBlendFactor3;varying vec4 vPositionFromLight3[SHADOWCSMNUM_CASCADES3];varying float vDepthMetric3[SHADOWCSMNUM_CASCADES3];varying vec4 vPositionFromCamera3;
#if defined(SHADOWPCSS3)
uniform highp sampler2DArrayShadow shadowTexture3;uniform highp sampler2DArray depthTexture3;uniform vec2 lightSizeUVCorrection3[SHADOWCSMNUM_CASCADES3];uniform float depthCorrection3[SHADOWCSMNUM_CASCADES3];uniform float penumbraDarkness3;
#elif defined(SHADOWPCF3)
uniform highp sampler2DArrayShadow shadowTexture3;
#else
uniform highp sampler2DArray shadowTexture3;
#endif
#ifdef SHADOWCSMDEBUG3
const vec3 vCascadeColorsMultiplier3[8]=vec3[8]
(
vec3 ( 1.5,0.0,0.0 ),
vec3 ( 0.0,1.5,0.0 ),
vec3 ( 0.0,0.0,5.5 ),
vec3 ( 1.5,0.0,5.5 ),
vec3 ( 1.5,1.5,0.0 ),
vec3 ( 1.0,1.0,1.0 ),
vec3 ( 0.0,1.0,5.5 ),
vec3 ( 0.5,3.5,0.75 )
);vec3 shadowDebug3;
#endif
#ifdef SHADOWCSMUSESHADOWMAXZ3
int index3=-1;
#else
int index3=SHADOWCSMNUM_CASCADES3-1;
#endif
float diff3=0.;
#elif defined(SHADOWCUBE3)
uniform samplerCube shadowTexture3;
#else
varying vec4 vPositionFromLight3;varying float vDepthMetric3;
#if defined(SHADOWPCSS3)
uniform highp sampler2DShadow shadowTexture3;uniform highp sampler2D depthTexture3;
#elif defined(SHADOWPCF3)
uniform highp sampler2DShadow shadowTexture3;
#else
uniform sampler2D shadowTexture3;
#endif
uniform mat4 lightMatrix3;
#endif
uniform vec4 shadowsInfo3;uniform vec2 depthValues3;
#endif
#ifdef SPOTLIGHT3
uniform vec4 vLightDirection3;uniform vec4 vLightFalloff3;
#elif defined(POINTLIGHT3)
uniform vec4 vLightFalloff3;
#elif defined(HEMILIGHT3)
uniform vec3 vLightGround3;
#endif
#ifdef AREALIGHT3
uniform vec4 vLightWidth3;uniform vec4 vLightHeight3;
#ifdef RECTAREALIGHTEMISSIONTEXTURE3
uniform sampler2D rectAreaLightEmissionTexture3;
#endif
#endif
#ifdef IESLIGHTTEXTURE3
uniform sampler2D iesLightTexture3;
#endif
#ifdef PROJECTEDLIGHTTEXTURE3
uniform mat4 textureProjectionMatrix3;uniform sampler2D projectionLightTexture3;
#endif
#ifdef CLUSTLIGHT3
uniform vec2 vSliceData3;uniform vec2 vSliceRanges3[CLUSTLIGHT_SLICES];uniform sampler2D lightDataTexture3;uniform highp sampler2D tileMaskTexture3;
#endif
#endif


struct lightingInfo
{vec3 diffuse;
#ifdef SPECULARTERM
vec3 specular;
#endif
#ifdef NDOTL
float ndl;
#endif
};lightingInfo computeLighting(vec3 viewDirectionW,vec3 vNormal,vec4 lightData,vec3 diffuseColor,vec3 specularColor,float range,float glossiness) {lightingInfo result;vec3 lightVectorW;float attenuation=1.0;if (lightData.w==0.)
{vec3 direction=lightData.xyz-vPositionW;
#if defined(SKIP_OUT_OF_RANGE_LIGHTING) && !defined(NDOTL)
if (dot(direction,direction)>=range*range) {result.diffuse=vec3(0.);
#ifdef SPECULARTERM
result.specular=vec3(0.);
#endif
return result;}
#endif
attenuation=max(0.,1.0-length(direction)/range);lightVectorW=normalize(direction);}
else
{lightVectorW=normalize(-lightData.xyz);}
float ndl=max(0.,dot(vNormal,lightVectorW));
#ifdef NDOTL
result.ndl=ndl;
#endif
result.diffuse=ndl*diffuseColor*attenuation;
#ifdef SPECULARTERM
vec3 angleW=normalize(viewDirectionW+lightVectorW);float specComp=max(0.,dot(vNormal,angleW));specComp=pow(specComp,max(1.,glossiness));result.specular=specComp*specularColor*attenuation;
#endif
return result;}
float getAttenuation(float cosAngle,float exponent) {return max(0.,pow(cosAngle,exponent));}
float getIESAttenuation(float cosAngle,sampler2D iesLightSampler) {float angle=acos(cosAngle)/PI;return texture2D(iesLightSampler,vec2(angle,0.)).r;}
lightingInfo basicSpotLighting(vec3 viewDirectionW,vec3 lightVectorW,vec3 vNormal,float attenuation,vec3 diffuseColor,vec3 specularColor,float glossiness) {lightingInfo result; 
float ndl=max(0.,dot(vNormal,lightVectorW));
#ifdef NDOTL
result.ndl=ndl;
#endif
result.diffuse=ndl*diffuseColor*attenuation;
#ifdef SPECULARTERM
vec3 angleW=normalize(viewDirectionW+lightVectorW);float specComp=max(0.,dot(vNormal,angleW));specComp=pow(specComp,max(1.,glossiness));result.specular=specComp*specularColor*attenuation;
#endif
return result;}
lightingInfo computeIESSpotLighting(vec3 viewDirectionW,vec3 vNormal,vec4 lightData,vec4 lightDirection,vec3 diffuseColor,vec3 specularColor,float range,float glossiness,sampler2D iesLightSampler) { 
vec3 direction=lightData.xyz-vPositionW;
#if defined(SKIP_OUT_OF_RANGE_LIGHTING) && !defined(NDOTL)
if (dot(direction,direction)>=range*range) {lightingInfo result;result.diffuse=vec3(0.);
#ifdef SPECULARTERM
result.specular=vec3(0.);
#endif
return result;}
#endif
vec3 lightVectorW=normalize(direction);float attenuation=max(0.,1.0-length(direction)/range);float dotProduct=dot(lightDirection.xyz,-lightVectorW);float cosAngle=max(0.,dotProduct);if (cosAngle>=lightDirection.w)
{ 
attenuation*=getIESAttenuation(dotProduct,iesLightSampler);return basicSpotLighting(viewDirectionW,lightVectorW,vNormal,attenuation,diffuseColor,specularColor,glossiness);}
lightingInfo result;result.diffuse=vec3(0.);
#ifdef SPECULARTERM
result.specular=vec3(0.);
#endif
#ifdef NDOTL
result.ndl=0.;
#endif
return result;}
lightingInfo computeSpotLighting(vec3 viewDirectionW,vec3 vNormal,vec4 lightData,vec4 lightDirection,vec3 diffuseColor,vec3 specularColor,float range,float glossiness) {vec3 direction=lightData.xyz-vPositionW;
#if defined(SKIP_OUT_OF_RANGE_LIGHTING) && !defined(NDOTL)
if (dot(direction,direction)>=range*range) {lightingInfo result;result.diffuse=vec3(0.);
#ifdef SPECULARTERM
result.specular=vec3(0.);
#endif
return result;}
#endif
vec3 lightVectorW=normalize(direction);float attenuation=max(0.,1.0-length(direction)/range);float cosAngle=max(0.,dot(lightDirection.xyz,-lightVectorW));if (cosAngle>=lightDirection.w)
{ 
attenuation*=getAttenuation(cosAngle,lightData.w);return basicSpotLighting(viewDirectionW,lightVectorW,vNormal,attenuation,diffuseColor,specularColor,glossiness);}
lightingInfo result;result.diffuse=vec3(0.);
#ifdef SPECULARTERM
result.specular=vec3(0.);
#endif
#ifdef NDOTL
result.ndl=0.;
#endif
return result;}
lightingInfo computeHemisphericLighting(vec3 viewDirectionW,vec3 vNormal,vec4 lightData,vec3 diffuseColor,vec3 specularColor,vec3 groundColor,float glossiness) {lightingInfo result;float ndl=dot(vNormal,lightData.xyz)*0.5+0.5;
#ifdef NDOTL
result.ndl=ndl;
#endif
result.diffuse=mix(groundColor,diffuseColor,ndl);
#ifdef SPECULARTERM
vec3 angleW=normalize(viewDirectionW+lightData.xyz);float specComp=max(0.,dot(vNormal,angleW));specComp=pow(specComp,max(1.,glossiness));result.specular=specComp*specularColor;
#endif
return result;}
#define inline
vec3 computeProjectionTextureDiffuseLighting(sampler2D projectionLightSampler,mat4 textureProjectionMatrix,vec3 posW){vec4 strq=textureProjectionMatrix*vec4(posW,1.0);strq/=strq.w;vec3 textureColor=texture2D(projectionLightSampler,strq.xy).rgb;return textureColor;}
#if defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
vec2 LTCUv( const in vec3 N,const in vec3 V,const in float roughness ) {const float LUTSIZE=64.0;const float LUTSCALE=( LUTSIZE-1.0 )/LUTSIZE;const float LUTBIAS=0.5/LUTSIZE;float dotNV=saturate( dot( N,V ) );vec2 uv=vec2( roughness,sqrt( 1.0-dotNV ) );uv=uv*LUTSCALE+LUTBIAS;return uv;}
float LTCClippedSphereFormFactor( const in vec3 f ) {float l=length( f );return max( ( l*l+f.z )/( l+1.0 ),0.0 );}
vec3 LTCEdgeVectorFormFactor( const in vec3 v1,const in vec3 v2 ) {float x=dot( v1,v2 );float y=abs( x );float a=0.8543985+( 0.4965155+0.0145206*y )*y;float b=3.4175940+( 4.1616724+y )*y;float v=a/b;float thetaSintheta=0.0;if( x>0.0 )
{thetaSintheta=v;}
else
{thetaSintheta=0.5*inversesqrt( max( 1.0-x*x,1e-7 ) )-v;}
return cross( v1,v2 )*thetaSintheta;}
vec3 LTCEvaluate( const in vec3 N,const in vec3 V,const in vec3 P,const in mat3 mInv,const in vec3 rectCoords[ 4 ] ) {vec3 v1=rectCoords[ 1 ]-rectCoords[ 0 ];vec3 v2=rectCoords[ 3 ]-rectCoords[ 0 ];vec3 lightNormal=cross( v1,v2 );if( dot( lightNormal,P-rectCoords[ 0 ] )<0.0 ) return vec3( 0.0 );vec3 T1,T2;T1=normalize( V-N*dot( V,N ) );T2=- cross( N,T1 ); 
mat3 mat=mInv*transposeMat3( mat3( T1,T2,N ) );vec3 coords[ 4 ];coords[ 0 ]=mat*( rectCoords[ 0 ]-P );coords[ 1 ]=mat*( rectCoords[ 1 ]-P );coords[ 2 ]=mat*( rectCoords[ 2 ]-P );coords[ 3 ]=mat*( rectCoords[ 3 ]-P );coords[ 0 ]=normalize( coords[ 0 ] );coords[ 1 ]=normalize( coords[ 1 ] );coords[ 2 ]=normalize( coords[ 2 ] );coords[ 3 ]=normalize( coords[ 3 ] );vec3 vectorFormFactor=vec3( 0.0 );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 0 ],coords[ 1 ] );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 1 ],coords[ 2 ] );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 2 ],coords[ 3 ] );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 3 ],coords[ 0 ] );float result=LTCClippedSphereFormFactor( vectorFormFactor );return vec3( result );}
vec3 FetchDiffuseFilteredTexture(sampler2D texLightFiltered,vec3 p1_,vec3 p2_,vec3 p3_,vec3 p4_)
{vec3 V1=p2_-p1_;vec3 V2=p4_-p1_;vec3 planeOrtho=(cross(V1,V2));float planeAreaSquared=dot(planeOrtho,planeOrtho);float planeDistxPlaneArea=dot(planeOrtho,p1_);vec3 P=planeDistxPlaneArea*planeOrtho/planeAreaSquared-p1_;float dot_V1_V2=dot(V1,V2);float inv_dot_V1_V1=1.0/dot(V1,V1);vec3 V2_=V2-V1*dot_V1_V2*inv_dot_V1_V1;vec2 Puv;Puv.y=dot(V2_,P)/dot(V2_,V2_);Puv.x=dot(V1,P)*inv_dot_V1_V1-dot_V1_V2*inv_dot_V1_V1*Puv.y ;float d=abs(planeDistxPlaneArea)/pow(planeAreaSquared,0.75);float sampleLOD=log(2048.0*d)/log(3.0);vec2 sampleUV=vec2(0.125,0.125)+(vec2(0.75)*Puv);sampleUV.x=1.0-sampleUV.x;return texture2DLodEXT(texLightFiltered,sampleUV,sampleLOD).rgb;}
vec3 LTCEvaluateWithEmission( const in vec3 N,const in vec3 V,const in vec3 P,const in mat3 mInv,const in vec3 rectCoords[ 4 ],const in sampler2D texFilteredMap ) {vec3 v1=rectCoords[ 1 ]-rectCoords[ 0 ];vec3 v2=rectCoords[ 3 ]-rectCoords[ 0 ];vec3 lightNormal=cross( v1,v2 );if( dot( lightNormal,P-rectCoords[ 0 ] )<0.0 ) return vec3( 0.0 );vec3 T1,T2;T1=normalize( V-N*dot( V,N ) );T2=- cross( N,T1 ); 
mat3 mat=mInv*transposeMat3( mat3( T1,T2,N ) );vec3 coords[ 4 ];coords[ 0 ]=mat*( rectCoords[ 0 ]-P );coords[ 1 ]=mat*( rectCoords[ 1 ]-P );coords[ 2 ]=mat*( rectCoords[ 2 ]-P );coords[ 3 ]=mat*( rectCoords[ 3 ]-P );vec3 textureLight=FetchDiffuseFilteredTexture(texFilteredMap,coords[0],coords[1],coords[2],coords[3]);coords[ 0 ]=normalize( coords[ 0 ] );coords[ 1 ]=normalize( coords[ 1 ] );coords[ 2 ]=normalize( coords[ 2 ] );coords[ 3 ]=normalize( coords[ 3 ] );vec3 vectorFormFactor=vec3( 0.0 );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 0 ],coords[ 1 ] );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 1 ],coords[ 2 ] );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 2 ],coords[ 3 ] );vectorFormFactor+=LTCEdgeVectorFormFactor( coords[ 3 ],coords[ 0 ] );float result=LTCClippedSphereFormFactor( vectorFormFactor );return vec3( result )*textureLight;}
struct areaLightData
{vec3 Diffuse;vec3 Specular;vec4 Fresnel;};
#define inline
areaLightData computeAreaLightSpecularDiffuseFresnel(const in sampler2D ltc1,const in sampler2D ltc2,const in vec3 viewDir,const in vec3 normal,const in vec3 position,const in vec3 lightPos,const in vec3 halfWidth,const in vec3 halfHeight,const in float roughness) 
{areaLightData result;vec3 rectCoords[ 4 ];rectCoords[ 0 ]=lightPos+halfWidth-halfHeight; 
rectCoords[ 1 ]=lightPos-halfWidth-halfHeight;rectCoords[ 2 ]=lightPos-halfWidth+halfHeight;rectCoords[ 3 ]=lightPos+halfWidth+halfHeight;
#ifdef SPECULARTERM
vec2 uv=LTCUv( normal,viewDir,roughness );vec4 t1=texture2D( ltc1,uv );vec4 t2=texture2D( ltc2,uv );mat3 mInv=mat3(
vec3( t1.x,0,t1.y ),
vec3( 0,1, 0 ),
vec3( t1.z,0,t1.w )
);result.Specular=LTCEvaluate( normal,viewDir,position,mInv,rectCoords );result.Fresnel=t2;
#endif
result.Diffuse=LTCEvaluate( normal,viewDir,position,mat3( 1.0 ),rectCoords );return result;}
#define inline
areaLightData computeAreaLightSpecularDiffuseFresnelWithEmission(const in sampler2D ltc1,const in sampler2D ltc2,const in sampler2D texFilteredMap,const in vec3 viewDir,const in vec3 normal,const in vec3 position,const in vec3 lightPos,const in vec3 halfWidth,const in vec3 halfHeight,const in float roughness) 
{areaLightData result;vec3 rectCoords[ 4 ];rectCoords[ 0 ]=lightPos+halfWidth-halfHeight; 
rectCoords[ 1 ]=lightPos-halfWidth-halfHeight;rectCoords[ 2 ]=lightPos-halfWidth+halfHeight;rectCoords[ 3 ]=lightPos+halfWidth+halfHeight;
#ifdef SPECULARTERM
vec2 uv=LTCUv( normal,viewDir,roughness );vec4 t1=texture2D( ltc1,uv );vec4 t2=texture2D( ltc2,uv );mat3 mInv=mat3(
vec3( t1.x,0,t1.y ),
vec3( 0,1, 0 ),
vec3( t1.z,0,t1.w )
);result.Specular=LTCEvaluateWithEmission( normal,viewDir,position,mInv,rectCoords,texFilteredMap );result.Fresnel=t2;
#endif
result.Diffuse=LTCEvaluateWithEmission( normal,viewDir,position,mat3( 1.0 ),rectCoords,texFilteredMap );return result;}
uniform sampler2D areaLightsLTC1Sampler;uniform sampler2D areaLightsLTC2Sampler;
#define inline
lightingInfo computeAreaLighting(sampler2D ltc1,sampler2D ltc2,vec3 viewDirectionW,vec3 vNormal,vec3 vPosition,vec3 lightPosition,vec3 halfWidth,vec3 halfHeight,vec3 diffuseColor,vec3 specularColor,float roughness) 
{lightingInfo result;areaLightData data=computeAreaLightSpecularDiffuseFresnel(ltc1,ltc2,viewDirectionW,vNormal,vPosition,lightPosition,halfWidth,halfHeight,roughness);
#ifdef SPECULARTERM
vec3 fresnel=( specularColor*data.Fresnel.x+( vec3( 1.0 )-specularColor )*data.Fresnel.y );result.specular+=specularColor*fresnel*data.Specular;
#endif
result.diffuse+=diffuseColor*data.Diffuse;return result;}
lightingInfo computeAreaLightingWithTexture(sampler2D ltc1,sampler2D ltc2,sampler2D emissionTexture,vec3 viewDirectionW,vec3 vNormal,vec3 vPosition,vec3 lightPosition,vec3 halfWidth,vec3 halfHeight,vec3 diffuseColor,vec3 specularColor,float roughness) 
{lightingInfo result;areaLightData data=computeAreaLightSpecularDiffuseFresnelWithEmission(ltc1,ltc2,emissionTexture,viewDirectionW,vNormal,vPosition,lightPosition,halfWidth,halfHeight,roughness);
#ifdef SPECULARTERM
vec3 fresnel=( specularColor*data.Fresnel.x+( vec3( 1.0 )-specularColor )*data.Fresnel.y );result.specular+=specularColor*fresnel*data.Specular;
#endif
result.diffuse+=diffuseColor*data.Diffuse;return result;}
#endif
#if defined(CLUSTLIGHT_BATCH) && CLUSTLIGHT_BATCH>0
struct ClusteredLight {vec4 vLightData;vec4 vLightDiffuse;vec4 vLightSpecular;vec4 vLightDirection;vec4 vLightFalloff;};
#define inline
ClusteredLight getClusteredLight(sampler2D lightDataTexture,int index) {return ClusteredLight(
texelFetch(lightDataTexture,ivec2(0,index),0),
texelFetch(lightDataTexture,ivec2(1,index),0),
texelFetch(lightDataTexture,ivec2(2,index),0),
texelFetch(lightDataTexture,ivec2(3,index),0),
texelFetch(lightDataTexture,ivec2(4,index),0)
);}
int getClusteredSliceIndex(vec2 sliceData,float viewDepth) {return int(log(viewDepth)*sliceData.x+sliceData.y);}

#define inline
lightingInfo computeClusteredLighting(
sampler2D lightDataTexture,
sampler2D tileMaskTexture,
vec3 viewDirectionW,
vec3 vNormal,
vec4 lightData,
ivec2 sliceRange,
float glossiness
) {lightingInfo result;ivec2 tilePosition=ivec2(gl_FragCoord.xy*lightData.xy);int maskHeight=int(lightData.z);tilePosition.y=min(tilePosition.y,maskHeight-1);ivec2 batchRange=sliceRange/CLUSTLIGHT_BATCH;int batchOffset=batchRange.x*CLUSTLIGHT_BATCH;tilePosition.y+=maskHeight*batchRange.x;for (int i=batchRange.x; i<=batchRange.y; i+=1) {uint mask=uint(texelFetch(tileMaskTexture,tilePosition,0).r);tilePosition.y+=maskHeight;int maskOffset=max(sliceRange.x-batchOffset,0);int maskWidth=min(sliceRange.y-batchOffset+1,CLUSTLIGHT_BATCH);mask=extractBits(mask,maskOffset,maskWidth);while (mask != 0u) {uint bit=mask & -mask;mask ^= bit;int position=onlyBitPosition(bit);ClusteredLight light=getClusteredLight(lightDataTexture,batchOffset+maskOffset+position);lightingInfo info;if (light.vLightDirection.w<0.0) {info=computeLighting(viewDirectionW,vNormal,light.vLightData,light.vLightDiffuse.rgb,light.vLightSpecular.rgb,light.vLightDiffuse.a,glossiness);} else {info=computeSpotLighting(viewDirectionW,vNormal,light.vLightData,light.vLightDirection,light.vLightDiffuse.rgb,light.vLightSpecular.rgb,light.vLightDiffuse.a,glossiness);}
result.diffuse+=info.diffuse;
#ifdef SPECULARTERM
result.specular+=info.specular;
#endif
}
batchOffset+=CLUSTLIGHT_BATCH;}
return result;}
#endif

#ifdef SHADOWS
#if defined(WEBGL2) || defined(WEBGPU) || defined(NATIVE)
#define TEXTUREFUNC(s,c,l) texture2DLodEXT(s,c,l)
#else
#define TEXTUREFUNC(s,c,b) texture2D(s,c,b)
#endif
#ifndef SHADOWFLOAT
float unpack(vec4 color)
{const vec4 bit_shift=vec4(1.0/(255.0*255.0*255.0),1.0/(255.0*255.0),1.0/255.0,1.0);return dot(color,bit_shift);}
#endif
float computeFallOff(float value,vec2 clipSpace,float frustumEdgeFalloff)
{float mask=smoothstep(1.0-frustumEdgeFalloff,1.00000012,clamp(dot(clipSpace,clipSpace),0.,1.));return mix(value,1.0,mask);}
#define inline
float computeShadowCube(vec3 worldPos,vec3 lightPosition,samplerCube shadowSampler,float darkness,vec2 depthValues)
{vec3 directionToLight=worldPos-lightPosition;float depth=length(directionToLight);depth=(depth+depthValues.x)/(depthValues.y);depth=clamp(depth,0.,1.0);directionToLight=normalize(directionToLight);directionToLight.y=-directionToLight.y;
#ifndef SHADOWFLOAT
float shadow=unpack(textureCube(shadowSampler,directionToLight));
#else
float shadow=textureCube(shadowSampler,directionToLight).x;
#endif
return depth>shadow ? darkness : 1.0;}
#define inline
float computeShadowWithPoissonSamplingCube(vec3 worldPos,vec3 lightPosition,samplerCube shadowSampler,float mapSize,float darkness,vec2 depthValues)
{vec3 directionToLight=worldPos-lightPosition;float depth=length(directionToLight);depth=(depth+depthValues.x)/(depthValues.y);depth=clamp(depth,0.,1.0);directionToLight=normalize(directionToLight);directionToLight.y=-directionToLight.y;float visibility=1.;vec3 poissonDisk[4];poissonDisk[0]=vec3(-1.0,1.0,-1.0);poissonDisk[1]=vec3(1.0,-1.0,-1.0);poissonDisk[2]=vec3(-1.0,-1.0,-1.0);poissonDisk[3]=vec3(1.0,-1.0,1.0);
#ifndef SHADOWFLOAT
if (unpack(textureCube(shadowSampler,directionToLight+poissonDisk[0]*mapSize))<depth) visibility-=0.25;if (unpack(textureCube(shadowSampler,directionToLight+poissonDisk[1]*mapSize))<depth) visibility-=0.25;if (unpack(textureCube(shadowSampler,directionToLight+poissonDisk[2]*mapSize))<depth) visibility-=0.25;if (unpack(textureCube(shadowSampler,directionToLight+poissonDisk[3]*mapSize))<depth) visibility-=0.25;
#else
if (textureCube(shadowSampler,directionToLight+poissonDisk[0]*mapSize).x<depth) visibility-=0.25;if (textureCube(shadowSampler,directionToLight+poissonDisk[1]*mapSize).x<depth) visibility-=0.25;if (textureCube(shadowSampler,directionToLight+poissonDisk[2]*mapSize).x<depth) visibility-=0.25;if (textureCube(shadowSampler,directionToLight+poissonDisk[3]*mapSize).x<depth) visibility-=0.25;
#endif
return min(1.0,visibility+darkness);}
#define inline
float computeShadowWithESMCube(vec3 worldPos,vec3 lightPosition,samplerCube shadowSampler,float darkness,float depthScale,vec2 depthValues)
{vec3 directionToLight=worldPos-lightPosition;float depth=length(directionToLight);depth=(depth+depthValues.x)/(depthValues.y);float shadowPixelDepth=clamp(depth,0.,1.0);directionToLight=normalize(directionToLight);directionToLight.y=-directionToLight.y;
#ifndef SHADOWFLOAT
float shadowMapSample=unpack(textureCube(shadowSampler,directionToLight));
#else
float shadowMapSample=textureCube(shadowSampler,directionToLight).x;
#endif
float esm=1.0-clamp(exp(min(87.,depthScale*shadowPixelDepth))*shadowMapSample,0.,1.-darkness);return esm;}
#define inline
float computeShadowWithCloseESMCube(vec3 worldPos,vec3 lightPosition,samplerCube shadowSampler,float darkness,float depthScale,vec2 depthValues)
{vec3 directionToLight=worldPos-lightPosition;float depth=length(directionToLight);depth=(depth+depthValues.x)/(depthValues.y);float shadowPixelDepth=clamp(depth,0.,1.0);directionToLight=normalize(directionToLight);directionToLight.y=-directionToLight.y;
#ifndef SHADOWFLOAT
float shadowMapSample=unpack(textureCube(shadowSampler,directionToLight));
#else
float shadowMapSample=textureCube(shadowSampler,directionToLight).x;
#endif
float esm=clamp(exp(min(87.,-depthScale*(shadowPixelDepth-shadowMapSample))),darkness,1.);return esm;}
#if defined(WEBGL2) || defined(WEBGPU) || defined(NATIVE)
#define inline
float computeShadowCSM(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArray shadowSampler,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec2 uv=0.5*clipSpace.xy+vec2(0.5);vec3 uvLayer=vec3(uv.x,uv.y,layer);float shadowPixelDepth=clamp(depthMetric,0.,1.0);
#ifndef SHADOWFLOAT
float shadow=unpack(texture2D(shadowSampler,uvLayer));
#else
float shadow=texture2D(shadowSampler,uvLayer).x;
#endif
return shadowPixelDepth>shadow ? computeFallOff(darkness,clipSpace.xy,frustumEdgeFalloff) : 1.;}
#endif
#define inline
float computeShadow(vec4 vPositionFromLight,float depthMetric,sampler2D shadowSampler,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec2 uv=0.5*clipSpace.xy+vec2(0.5);if (uv.x<0. || uv.x>1.0 || uv.y<0. || uv.y>1.0)
{return 1.0;}
else
{float shadowPixelDepth=clamp(depthMetric,0.,1.0);
#ifndef SHADOWFLOAT
float shadow=unpack(TEXTUREFUNC(shadowSampler,uv,0.));
#else
float shadow=TEXTUREFUNC(shadowSampler,uv,0.).x;
#endif
return shadowPixelDepth>shadow ? computeFallOff(darkness,clipSpace.xy,frustumEdgeFalloff) : 1.;}}
#define inline
float computeShadowWithPoissonSampling(vec4 vPositionFromLight,float depthMetric,sampler2D shadowSampler,float mapSize,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec2 uv=0.5*clipSpace.xy+vec2(0.5);if (uv.x<0. || uv.x>1.0 || uv.y<0. || uv.y>1.0)
{return 1.0;}
else
{float shadowPixelDepth=clamp(depthMetric,0.,1.0);float visibility=1.;vec2 poissonDisk[4];poissonDisk[0]=vec2(-0.94201624,-0.39906216);poissonDisk[1]=vec2(0.94558609,-0.76890725);poissonDisk[2]=vec2(-0.094184101,-0.92938870);poissonDisk[3]=vec2(0.34495938,0.29387760);
#ifndef SHADOWFLOAT
if (unpack(TEXTUREFUNC(shadowSampler,uv+poissonDisk[0]*mapSize,0.))<shadowPixelDepth) visibility-=0.25;if (unpack(TEXTUREFUNC(shadowSampler,uv+poissonDisk[1]*mapSize,0.))<shadowPixelDepth) visibility-=0.25;if (unpack(TEXTUREFUNC(shadowSampler,uv+poissonDisk[2]*mapSize,0.))<shadowPixelDepth) visibility-=0.25;if (unpack(TEXTUREFUNC(shadowSampler,uv+poissonDisk[3]*mapSize,0.))<shadowPixelDepth) visibility-=0.25;
#else
if (TEXTUREFUNC(shadowSampler,uv+poissonDisk[0]*mapSize,0.).x<shadowPixelDepth) visibility-=0.25;if (TEXTUREFUNC(shadowSampler,uv+poissonDisk[1]*mapSize,0.).x<shadowPixelDepth) visibility-=0.25;if (TEXTUREFUNC(shadowSampler,uv+poissonDisk[2]*mapSize,0.).x<shadowPixelDepth) visibility-=0.25;if (TEXTUREFUNC(shadowSampler,uv+poissonDisk[3]*mapSize,0.).x<shadowPixelDepth) visibility-=0.25;
#endif
return computeFallOff(min(1.0,visibility+darkness),clipSpace.xy,frustumEdgeFalloff);}}
#define inline
float computeShadowWithESM(vec4 vPositionFromLight,float depthMetric,sampler2D shadowSampler,float darkness,float depthScale,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec2 uv=0.5*clipSpace.xy+vec2(0.5);if (uv.x<0. || uv.x>1.0 || uv.y<0. || uv.y>1.0)
{return 1.0;}
else
{float shadowPixelDepth=clamp(depthMetric,0.,1.0);
#ifndef SHADOWFLOAT
float shadowMapSample=unpack(TEXTUREFUNC(shadowSampler,uv,0.));
#else
float shadowMapSample=TEXTUREFUNC(shadowSampler,uv,0.).x;
#endif
float esm=1.0-clamp(exp(min(87.,depthScale*shadowPixelDepth))*shadowMapSample,0.,1.-darkness);return computeFallOff(esm,clipSpace.xy,frustumEdgeFalloff);}}
#define inline
float computeShadowWithCloseESM(vec4 vPositionFromLight,float depthMetric,sampler2D shadowSampler,float darkness,float depthScale,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec2 uv=0.5*clipSpace.xy+vec2(0.5);if (uv.x<0. || uv.x>1.0 || uv.y<0. || uv.y>1.0)
{return 1.0;}
else
{float shadowPixelDepth=clamp(depthMetric,0.,1.0); 
#ifndef SHADOWFLOAT
float shadowMapSample=unpack(TEXTUREFUNC(shadowSampler,uv,0.));
#else
float shadowMapSample=TEXTUREFUNC(shadowSampler,uv,0.).x;
#endif
float esm=clamp(exp(min(87.,-depthScale*(shadowPixelDepth-shadowMapSample))),darkness,1.);return computeFallOff(esm,clipSpace.xy,frustumEdgeFalloff);}}
#ifdef IS_NDC_HALF_ZRANGE
#define ZINCLIP clipSpace.z
#else
#define ZINCLIP uvDepth.z
#endif
#if defined(WEBGL2) || defined(WEBGPU) || defined(NATIVE)
#define SMALLEST_ABOVE_ZERO 1.1754943508e-38
#define GREATEST_LESS_THAN_ONE 0.99999994
#define DISABLE_UNIFORMITY_ANALYSIS
#define inline
float computeShadowWithCSMPCF1(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArrayShadow shadowSampler,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));
#ifdef USE_REVERSE_DEPTHBUFFER
uvDepth.z=clamp(ZINCLIP,SMALLEST_ABOVE_ZERO,1.);
#else
uvDepth.z=clamp(ZINCLIP,0.,GREATEST_LESS_THAN_ONE);
#endif
vec4 uvDepthLayer=vec4(uvDepth.x,uvDepth.y,layer,uvDepth.z);float shadow=texture2D(shadowSampler,uvDepthLayer);shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}
#define inline
float computeShadowWithCSMPCF3(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArrayShadow shadowSampler,vec2 shadowMapSizeAndInverse,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));
#ifdef USE_REVERSE_DEPTHBUFFER
uvDepth.z=clamp(ZINCLIP,SMALLEST_ABOVE_ZERO,1.);
#else
uvDepth.z=clamp(ZINCLIP,0.,GREATEST_LESS_THAN_ONE);
#endif
vec2 uv=uvDepth.xy*shadowMapSizeAndInverse.x; 
uv+=0.5; 
vec2 st=fract(uv); 
vec2 base_uv=floor(uv)-0.5; 
base_uv*=shadowMapSizeAndInverse.y; 
vec2 uvw0=3.-2.*st;vec2 uvw1=1.+2.*st;vec2 u=vec2((2.-st.x)/uvw0.x-1.,st.x/uvw1.x+1.)*shadowMapSizeAndInverse.y;vec2 v=vec2((2.-st.y)/uvw0.y-1.,st.y/uvw1.y+1.)*shadowMapSizeAndInverse.y;float shadow=0.;shadow+=uvw0.x*uvw0.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[0],v[0]),layer,uvDepth.z));shadow+=uvw1.x*uvw0.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[1],v[0]),layer,uvDepth.z));shadow+=uvw0.x*uvw1.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[0],v[1]),layer,uvDepth.z));shadow+=uvw1.x*uvw1.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[1],v[1]),layer,uvDepth.z));shadow=shadow/16.;shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}
#define inline
float computeShadowWithCSMPCF5(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArrayShadow shadowSampler,vec2 shadowMapSizeAndInverse,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));
#ifdef USE_REVERSE_DEPTHBUFFER
uvDepth.z=clamp(ZINCLIP,SMALLEST_ABOVE_ZERO,1.);
#else
uvDepth.z=clamp(ZINCLIP,0.,GREATEST_LESS_THAN_ONE);
#endif
vec2 uv=uvDepth.xy*shadowMapSizeAndInverse.x; 
uv+=0.5; 
vec2 st=fract(uv); 
vec2 base_uv=floor(uv)-0.5; 
base_uv*=shadowMapSizeAndInverse.y; 
vec2 uvw0=4.-3.*st;vec2 uvw1=vec2(7.);vec2 uvw2=1.+3.*st;vec3 u=vec3((3.-2.*st.x)/uvw0.x-2.,(3.+st.x)/uvw1.x,st.x/uvw2.x+2.)*shadowMapSizeAndInverse.y;vec3 v=vec3((3.-2.*st.y)/uvw0.y-2.,(3.+st.y)/uvw1.y,st.y/uvw2.y+2.)*shadowMapSizeAndInverse.y;float shadow=0.;shadow+=uvw0.x*uvw0.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[0],v[0]),layer,uvDepth.z));shadow+=uvw1.x*uvw0.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[1],v[0]),layer,uvDepth.z));shadow+=uvw2.x*uvw0.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[2],v[0]),layer,uvDepth.z));shadow+=uvw0.x*uvw1.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[0],v[1]),layer,uvDepth.z));shadow+=uvw1.x*uvw1.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[1],v[1]),layer,uvDepth.z));shadow+=uvw2.x*uvw1.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[2],v[1]),layer,uvDepth.z));shadow+=uvw0.x*uvw2.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[0],v[2]),layer,uvDepth.z));shadow+=uvw1.x*uvw2.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[1],v[2]),layer,uvDepth.z));shadow+=uvw2.x*uvw2.y*texture2D(shadowSampler,vec4(base_uv.xy+vec2(u[2],v[2]),layer,uvDepth.z));shadow=shadow/144.;shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}
#define inline
float computeShadowWithPCF1(vec4 vPositionFromLight,float depthMetric,highp sampler2DShadow shadowSampler,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));uvDepth.z=ZINCLIP;if (depthMetric<0.0 || depthMetric>1.0 || uvDepth.x<0. || uvDepth.x>1.0 || uvDepth.y<0. || uvDepth.y>1.0) {return 1.0;} else {float shadow=TEXTUREFUNC(shadowSampler,uvDepth,0.);shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}}
#define inline
float computeShadowWithPCF3(vec4 vPositionFromLight,float depthMetric,highp sampler2DShadow shadowSampler,vec2 shadowMapSizeAndInverse,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));uvDepth.z=ZINCLIP;if (depthMetric<0.0 || depthMetric>1.0 || uvDepth.x<0. || uvDepth.x>1.0 || uvDepth.y<0. || uvDepth.y>1.0) {return 1.0;} else {vec2 uv=uvDepth.xy*shadowMapSizeAndInverse.x; 
uv+=0.5; 
vec2 st=fract(uv); 
vec2 base_uv=floor(uv)-0.5; 
base_uv*=shadowMapSizeAndInverse.y; 
vec2 uvw0=3.-2.*st;vec2 uvw1=1.+2.*st;vec2 u=vec2((2.-st.x)/uvw0.x-1.,st.x/uvw1.x+1.)*shadowMapSizeAndInverse.y;vec2 v=vec2((2.-st.y)/uvw0.y-1.,st.y/uvw1.y+1.)*shadowMapSizeAndInverse.y;float shadow=0.;shadow+=uvw0.x*uvw0.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[0],v[0]),uvDepth.z),0.);shadow+=uvw1.x*uvw0.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[1],v[0]),uvDepth.z),0.);shadow+=uvw0.x*uvw1.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[0],v[1]),uvDepth.z),0.);shadow+=uvw1.x*uvw1.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[1],v[1]),uvDepth.z),0.);shadow=shadow/16.;shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}}
#define inline
float computeShadowWithPCF5(vec4 vPositionFromLight,float depthMetric,highp sampler2DShadow shadowSampler,vec2 shadowMapSizeAndInverse,float darkness,float frustumEdgeFalloff)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));uvDepth.z=ZINCLIP;if (depthMetric<0.0 || depthMetric>1.0 || uvDepth.x<0. || uvDepth.x>1.0 || uvDepth.y<0. || uvDepth.y>1.0) {return 1.0;} else {vec2 uv=uvDepth.xy*shadowMapSizeAndInverse.x; 
uv+=0.5; 
vec2 st=fract(uv); 
vec2 base_uv=floor(uv)-0.5; 
base_uv*=shadowMapSizeAndInverse.y; 
vec2 uvw0=4.-3.*st;vec2 uvw1=vec2(7.);vec2 uvw2=1.+3.*st;vec3 u=vec3((3.-2.*st.x)/uvw0.x-2.,(3.+st.x)/uvw1.x,st.x/uvw2.x+2.)*shadowMapSizeAndInverse.y;vec3 v=vec3((3.-2.*st.y)/uvw0.y-2.,(3.+st.y)/uvw1.y,st.y/uvw2.y+2.)*shadowMapSizeAndInverse.y;float shadow=0.;shadow+=uvw0.x*uvw0.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[0],v[0]),uvDepth.z),0.);shadow+=uvw1.x*uvw0.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[1],v[0]),uvDepth.z),0.);shadow+=uvw2.x*uvw0.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[2],v[0]),uvDepth.z),0.);shadow+=uvw0.x*uvw1.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[0],v[1]),uvDepth.z),0.);shadow+=uvw1.x*uvw1.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[1],v[1]),uvDepth.z),0.);shadow+=uvw2.x*uvw1.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[2],v[1]),uvDepth.z),0.);shadow+=uvw0.x*uvw2.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[0],v[2]),uvDepth.z),0.);shadow+=uvw1.x*uvw2.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[1],v[2]),uvDepth.z),0.);shadow+=uvw2.x*uvw2.y*TEXTUREFUNC(shadowSampler,vec3(base_uv.xy+vec2(u[2],v[2]),uvDepth.z),0.);shadow=shadow/144.;shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}}
const vec3 PoissonSamplers32[64]=vec3[64](
vec3(0.06407013,0.05409927,0.),
vec3(0.7366577,0.5789394,0.),
vec3(-0.6270542,-0.5320278,0.),
vec3(-0.4096107,0.8411095,0.),
vec3(0.6849564,-0.4990818,0.),
vec3(-0.874181,-0.04579735,0.),
vec3(0.9989998,0.0009880066,0.),
vec3(-0.004920578,-0.9151649,0.),
vec3(0.1805763,0.9747483,0.),
vec3(-0.2138451,0.2635818,0.),
vec3(0.109845,0.3884785,0.),
vec3(0.06876755,-0.3581074,0.),
vec3(0.374073,-0.7661266,0.),
vec3(0.3079132,-0.1216763,0.),
vec3(-0.3794335,-0.8271583,0.),
vec3(-0.203878,-0.07715034,0.),
vec3(0.5912697,0.1469799,0.),
vec3(-0.88069,0.3031784,0.),
vec3(0.5040108,0.8283722,0.),
vec3(-0.5844124,0.5494877,0.),
vec3(0.6017799,-0.1726654,0.),
vec3(-0.5554981,0.1559997,0.),
vec3(-0.3016369,-0.3900928,0.),
vec3(-0.5550632,-0.1723762,0.),
vec3(0.925029,0.2995041,0.),
vec3(-0.2473137,0.5538505,0.),
vec3(0.9183037,-0.2862392,0.),
vec3(0.2469421,0.6718712,0.),
vec3(0.3916397,-0.4328209,0.),
vec3(-0.03576927,-0.6220032,0.),
vec3(-0.04661255,0.7995201,0.),
vec3(0.4402924,0.3640312,0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.),
vec3(0.)
);const vec3 PoissonSamplers64[64]=vec3[64](
vec3(-0.613392,0.617481,0.),
vec3(0.170019,-0.040254,0.),
vec3(-0.299417,0.791925,0.),
vec3(0.645680,0.493210,0.),
vec3(-0.651784,0.717887,0.),
vec3(0.421003,0.027070,0.),
vec3(-0.817194,-0.271096,0.),
vec3(-0.705374,-0.668203,0.),
vec3(0.977050,-0.108615,0.),
vec3(0.063326,0.142369,0.),
vec3(0.203528,0.214331,0.),
vec3(-0.667531,0.326090,0.),
vec3(-0.098422,-0.295755,0.),
vec3(-0.885922,0.215369,0.),
vec3(0.566637,0.605213,0.),
vec3(0.039766,-0.396100,0.),
vec3(0.751946,0.453352,0.),
vec3(0.078707,-0.715323,0.),
vec3(-0.075838,-0.529344,0.),
vec3(0.724479,-0.580798,0.),
vec3(0.222999,-0.215125,0.),
vec3(-0.467574,-0.405438,0.),
vec3(-0.248268,-0.814753,0.),
vec3(0.354411,-0.887570,0.),
vec3(0.175817,0.382366,0.),
vec3(0.487472,-0.063082,0.),
vec3(-0.084078,0.898312,0.),
vec3(0.488876,-0.783441,0.),
vec3(0.470016,0.217933,0.),
vec3(-0.696890,-0.549791,0.),
vec3(-0.149693,0.605762,0.),
vec3(0.034211,0.979980,0.),
vec3(0.503098,-0.308878,0.),
vec3(-0.016205,-0.872921,0.),
vec3(0.385784,-0.393902,0.),
vec3(-0.146886,-0.859249,0.),
vec3(0.643361,0.164098,0.),
vec3(0.634388,-0.049471,0.),
vec3(-0.688894,0.007843,0.),
vec3(0.464034,-0.188818,0.),
vec3(-0.440840,0.137486,0.),
vec3(0.364483,0.511704,0.),
vec3(0.034028,0.325968,0.),
vec3(0.099094,-0.308023,0.),
vec3(0.693960,-0.366253,0.),
vec3(0.678884,-0.204688,0.),
vec3(0.001801,0.780328,0.),
vec3(0.145177,-0.898984,0.),
vec3(0.062655,-0.611866,0.),
vec3(0.315226,-0.604297,0.),
vec3(-0.780145,0.486251,0.),
vec3(-0.371868,0.882138,0.),
vec3(0.200476,0.494430,0.),
vec3(-0.494552,-0.711051,0.),
vec3(0.612476,0.705252,0.),
vec3(-0.578845,-0.768792,0.),
vec3(-0.772454,-0.090976,0.),
vec3(0.504440,0.372295,0.),
vec3(0.155736,0.065157,0.),
vec3(0.391522,0.849605,0.),
vec3(-0.620106,-0.328104,0.),
vec3(0.789239,-0.419965,0.),
vec3(-0.545396,0.538133,0.),
vec3(-0.178564,-0.596057,0.)
);
#define inline
float computeShadowWithCSMPCSS(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArray depthSampler,highp sampler2DArrayShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff,int searchTapCount,int pcfTapCount,vec3[64] poissonSamplers,vec2 lightSizeUVCorrection,float depthCorrection,float penumbraDarkness)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));
#ifdef USE_REVERSE_DEPTHBUFFER
uvDepth.z=clamp(ZINCLIP,SMALLEST_ABOVE_ZERO,1.);
#else
uvDepth.z=clamp(ZINCLIP,0.,GREATEST_LESS_THAN_ONE);
#endif
vec4 uvDepthLayer=vec4(uvDepth.x,uvDepth.y,layer,uvDepth.z);float blockerDepth=0.0;float sumBlockerDepth=0.0;float numBlocker=0.0;for (int i=0; i<searchTapCount; i ++) {blockerDepth=texture2D(depthSampler,vec3(uvDepth.xy+(lightSizeUV*lightSizeUVCorrection*shadowMapSizeInverse*PoissonSamplers32[i].xy),layer)).r;if (blockerDepth<depthMetric) {sumBlockerDepth+=blockerDepth;numBlocker++;}}
float avgBlockerDepth=sumBlockerDepth/numBlocker;float AAOffset=shadowMapSizeInverse*10.;float penumbraRatio=((depthMetric-avgBlockerDepth)*depthCorrection+AAOffset);vec4 filterRadius=vec4(penumbraRatio*lightSizeUV*lightSizeUVCorrection*shadowMapSizeInverse,0.,0.);float random=getRand(vPositionFromLight.xy);float rotationAngle=random*3.1415926;vec2 rotationVector=vec2(cos(rotationAngle),sin(rotationAngle));float shadow=0.;for (int i=0; i<pcfTapCount; i++) {vec4 offset=vec4(poissonSamplers[i],0.);offset=vec4(offset.x*rotationVector.x-offset.y*rotationVector.y,offset.y*rotationVector.x+offset.x*rotationVector.y,0.,0.);shadow+=texture2D(shadowSampler,uvDepthLayer+offset*filterRadius);}
shadow/=float(pcfTapCount);shadow=mix(shadow,1.,min((depthMetric-avgBlockerDepth)*depthCorrection*penumbraDarkness,1.));shadow=mix(darkness,1.,shadow);if (numBlocker<1.0) {return 1.0;}
else
{return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}}
#define inline
float computeShadowWithPCSS(vec4 vPositionFromLight,float depthMetric,sampler2D depthSampler,highp sampler2DShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff,int searchTapCount,int pcfTapCount,vec3[64] poissonSamplers)
{vec3 clipSpace=vPositionFromLight.xyz/vPositionFromLight.w;vec3 uvDepth=vec3(0.5*clipSpace.xyz+vec3(0.5));uvDepth.z=ZINCLIP;if (depthMetric<0.0 || depthMetric>1.0 || uvDepth.x<0. || uvDepth.x>1.0 || uvDepth.y<0. || uvDepth.y>1.0) {return 1.0;} else {float blockerDepth=0.0;float sumBlockerDepth=0.0;float numBlocker=0.0;for (int i=0; i<searchTapCount; i ++) {blockerDepth=TEXTUREFUNC(depthSampler,uvDepth.xy+(lightSizeUV*shadowMapSizeInverse*PoissonSamplers32[i].xy),0.).r;if (blockerDepth<depthMetric) {sumBlockerDepth+=blockerDepth;numBlocker++;}}
if (numBlocker<1.0) {return 1.0;}
else
{float avgBlockerDepth=sumBlockerDepth/numBlocker;float AAOffset=shadowMapSizeInverse*10.;float penumbraRatio=((depthMetric-avgBlockerDepth)+AAOffset);float filterRadius=penumbraRatio*lightSizeUV*shadowMapSizeInverse;float random=getRand(vPositionFromLight.xy);float rotationAngle=random*3.1415926;vec2 rotationVector=vec2(cos(rotationAngle),sin(rotationAngle));float shadow=0.;for (int i=0; i<pcfTapCount; i++) {vec3 offset=poissonSamplers[i];offset=vec3(offset.x*rotationVector.x-offset.y*rotationVector.y,offset.y*rotationVector.x+offset.x*rotationVector.y,0.);shadow+=TEXTUREFUNC(shadowSampler,uvDepth+offset*filterRadius,0.);}
shadow/=float(pcfTapCount);shadow=mix(shadow,1.,depthMetric-avgBlockerDepth);shadow=mix(darkness,1.,shadow);return computeFallOff(shadow,clipSpace.xy,frustumEdgeFalloff);}}}
#define inline
float computeShadowWithPCSS16(vec4 vPositionFromLight,float depthMetric,sampler2D depthSampler,highp sampler2DShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff)
{return computeShadowWithPCSS(vPositionFromLight,depthMetric,depthSampler,shadowSampler,shadowMapSizeInverse,lightSizeUV,darkness,frustumEdgeFalloff,16,16,PoissonSamplers32);}
#define inline
float computeShadowWithPCSS32(vec4 vPositionFromLight,float depthMetric,sampler2D depthSampler,highp sampler2DShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff)
{return computeShadowWithPCSS(vPositionFromLight,depthMetric,depthSampler,shadowSampler,shadowMapSizeInverse,lightSizeUV,darkness,frustumEdgeFalloff,16,32,PoissonSamplers32);}
#define inline
float computeShadowWithPCSS64(vec4 vPositionFromLight,float depthMetric,sampler2D depthSampler,highp sampler2DShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff)
{return computeShadowWithPCSS(vPositionFromLight,depthMetric,depthSampler,shadowSampler,shadowMapSizeInverse,lightSizeUV,darkness,frustumEdgeFalloff,32,64,PoissonSamplers64);}
#define inline
float computeShadowWithCSMPCSS16(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArray depthSampler,highp sampler2DArrayShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff,vec2 lightSizeUVCorrection,float depthCorrection,float penumbraDarkness)
{return computeShadowWithCSMPCSS(layer,vPositionFromLight,depthMetric,depthSampler,shadowSampler,shadowMapSizeInverse,lightSizeUV,darkness,frustumEdgeFalloff,16,16,PoissonSamplers32,lightSizeUVCorrection,depthCorrection,penumbraDarkness);}
#define inline
float computeShadowWithCSMPCSS32(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArray depthSampler,highp sampler2DArrayShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff,vec2 lightSizeUVCorrection,float depthCorrection,float penumbraDarkness)
{return computeShadowWithCSMPCSS(layer,vPositionFromLight,depthMetric,depthSampler,shadowSampler,shadowMapSizeInverse,lightSizeUV,darkness,frustumEdgeFalloff,16,32,PoissonSamplers32,lightSizeUVCorrection,depthCorrection,penumbraDarkness);}
#define inline
float computeShadowWithCSMPCSS64(float layer,vec4 vPositionFromLight,float depthMetric,highp sampler2DArray depthSampler,highp sampler2DArrayShadow shadowSampler,float shadowMapSizeInverse,float lightSizeUV,float darkness,float frustumEdgeFalloff,vec2 lightSizeUVCorrection,float depthCorrection,float penumbraDarkness)
{return computeShadowWithCSMPCSS(layer,vPositionFromLight,depthMetric,depthSampler,shadowSampler,shadowMapSizeInverse,lightSizeUV,darkness,frustumEdgeFalloff,32,64,PoissonSamplers64,lightSizeUVCorrection,depthCorrection,penumbraDarkness);}
#endif
#endif

#ifdef DIFFUSE
#if DIFFUSEDIRECTUV==1
#define vDiffuseUV vMainUV1
#elif DIFFUSEDIRECTUV==2
#define vDiffuseUV vMainUV2
#elif DIFFUSEDIRECTUV==3
#define vDiffuseUV vMainUV3
#elif DIFFUSEDIRECTUV==4
#define vDiffuseUV vMainUV4
#elif DIFFUSEDIRECTUV==5
#define vDiffuseUV vMainUV5
#elif DIFFUSEDIRECTUV==6
#define vDiffuseUV vMainUV6
#else
varying vec2 vDiffuseUV;
#endif
uniform sampler2D diffuseSampler;
#endif

#ifdef AMBIENT
#if AMBIENTDIRECTUV==1
#define vAmbientUV vMainUV1
#elif AMBIENTDIRECTUV==2
#define vAmbientUV vMainUV2
#elif AMBIENTDIRECTUV==3
#define vAmbientUV vMainUV3
#elif AMBIENTDIRECTUV==4
#define vAmbientUV vMainUV4
#elif AMBIENTDIRECTUV==5
#define vAmbientUV vMainUV5
#elif AMBIENTDIRECTUV==6
#define vAmbientUV vMainUV6
#else
varying vec2 vAmbientUV;
#endif
uniform sampler2D ambientSampler;
#endif

#ifdef OPACITY
#if OPACITYDIRECTUV==1
#define vOpacityUV vMainUV1
#elif OPACITYDIRECTUV==2
#define vOpacityUV vMainUV2
#elif OPACITYDIRECTUV==3
#define vOpacityUV vMainUV3
#elif OPACITYDIRECTUV==4
#define vOpacityUV vMainUV4
#elif OPACITYDIRECTUV==5
#define vOpacityUV vMainUV5
#elif OPACITYDIRECTUV==6
#define vOpacityUV vMainUV6
#else
varying vec2 vOpacityUV;
#endif
uniform sampler2D opacitySampler;
#endif

#ifdef EMISSIVE
#if EMISSIVEDIRECTUV==1
#define vEmissiveUV vMainUV1
#elif EMISSIVEDIRECTUV==2
#define vEmissiveUV vMainUV2
#elif EMISSIVEDIRECTUV==3
#define vEmissiveUV vMainUV3
#elif EMISSIVEDIRECTUV==4
#define vEmissiveUV vMainUV4
#elif EMISSIVEDIRECTUV==5
#define vEmissiveUV vMainUV5
#elif EMISSIVEDIRECTUV==6
#define vEmissiveUV vMainUV6
#else
varying vec2 vEmissiveUV;
#endif
uniform sampler2D emissiveSampler;
#endif

#ifdef LIGHTMAP
#if LIGHTMAPDIRECTUV==1
#define vLightmapUV vMainUV1
#elif LIGHTMAPDIRECTUV==2
#define vLightmapUV vMainUV2
#elif LIGHTMAPDIRECTUV==3
#define vLightmapUV vMainUV3
#elif LIGHTMAPDIRECTUV==4
#define vLightmapUV vMainUV4
#elif LIGHTMAPDIRECTUV==5
#define vLightmapUV vMainUV5
#elif LIGHTMAPDIRECTUV==6
#define vLightmapUV vMainUV6
#else
varying vec2 vLightmapUV;
#endif
uniform sampler2D lightmapSampler;
#endif

#ifdef DECAL
#if DECALDIRECTUV==1
#define vDecalUV vMainUV1
#elif DECALDIRECTUV==2
#define vDecalUV vMainUV2
#elif DECALDIRECTUV==3
#define vDecalUV vMainUV3
#elif DECALDIRECTUV==4
#define vDecalUV vMainUV4
#elif DECALDIRECTUV==5
#define vDecalUV vMainUV5
#elif DECALDIRECTUV==6
#define vDecalUV vMainUV6
#else
varying vec2 vDecalUV;
#endif
uniform sampler2D decalSampler;
#endif

#ifdef REFRACTION
#ifdef REFRACTIONMAP_3D
uniform samplerCube refractionCubeSampler;
#else
uniform sampler2D refraction2DSampler;
#endif
#endif
#if defined(SPECULARTERM)
#ifdef SPECULAR
#if SPECULARDIRECTUV==1
#define vSpecularUV vMainUV1
#elif SPECULARDIRECTUV==2
#define vSpecularUV vMainUV2
#elif SPECULARDIRECTUV==3
#define vSpecularUV vMainUV3
#elif SPECULARDIRECTUV==4
#define vSpecularUV vMainUV4
#elif SPECULARDIRECTUV==5
#define vSpecularUV vMainUV5
#elif SPECULARDIRECTUV==6
#define vSpecularUV vMainUV6
#else
varying vec2 vSpecularUV;
#endif
uniform sampler2D specularSampler;
#endif

#endif
#ifdef FRESNEL
float computeFresnelTerm(vec3 viewDirection,vec3 worldNormal,float bias,float power)
{float fresnelTerm=pow(bias+abs(dot(viewDirection,worldNormal)),power);return clamp(fresnelTerm,0.,1.);}
#endif

#ifdef REFLECTION
#ifdef REFLECTIONMAP_3D
uniform samplerCube reflectionCubeSampler;
#else
uniform sampler2D reflection2DSampler;
#endif
#ifdef REFLECTIONMAP_SKYBOX
varying vec3 vPositionUVW;
#else
#if defined(REFLECTIONMAP_EQUIRECTANGULAR_FIXED) || defined(REFLECTIONMAP_MIRROREDEQUIRECTANGULAR_FIXED)
varying vec3 vDirectionW;
#endif
#endif
vec3 computeFixedEquirectangularCoords(vec4 worldPos,vec3 worldNormal,vec3 direction)
{float lon=atan(direction.z,direction.x);float lat=acos(direction.y);vec2 sphereCoords=vec2(lon,lat)*RECIPROCAL_PI2*2.0;float s=sphereCoords.x*0.5+0.5;float t=sphereCoords.y;return vec3(s,t,0); }
vec3 computeMirroredFixedEquirectangularCoords(vec4 worldPos,vec3 worldNormal,vec3 direction)
{float lon=atan(direction.z,direction.x);float lat=acos(direction.y);vec2 sphereCoords=vec2(lon,lat)*RECIPROCAL_PI2*2.0;float s=sphereCoords.x*0.5+0.5;float t=sphereCoords.y;return vec3(1.0-s,t,0); }
vec3 computeEquirectangularCoords(vec4 worldPos,vec3 worldNormal,vec3 eyePosition,mat4 reflectionMatrix)
{vec3 cameraToVertex=normalize(worldPos.xyz-eyePosition);vec3 r=normalize(reflect(cameraToVertex,worldNormal));r=vec3(reflectionMatrix*vec4(r,0));float lon=atan(r.z,r.x);float lat=acos(r.y);vec2 sphereCoords=vec2(lon,lat)*RECIPROCAL_PI2*2.0;float s=sphereCoords.x*0.5+0.5;float t=sphereCoords.y;return vec3(s,t,0);}
vec3 computeSphericalCoords(vec4 worldPos,vec3 worldNormal,mat4 view,mat4 reflectionMatrix)
{vec3 viewDir=normalize(vec3(view*worldPos));vec3 viewNormal=normalize(vec3(view*vec4(worldNormal,0.0)));vec3 r=reflect(viewDir,viewNormal);r=vec3(reflectionMatrix*vec4(r,0));r.z=r.z-1.0;float m=2.0*length(r);return vec3(r.x/m+0.5,1.0-r.y/m-0.5,0);}
vec3 computePlanarCoords(vec4 worldPos,vec3 worldNormal,vec3 eyePosition,mat4 reflectionMatrix)
{vec3 viewDir=worldPos.xyz-eyePosition;vec3 coords=normalize(reflect(viewDir,worldNormal));return vec3(reflectionMatrix*vec4(coords,1));}
vec3 computeCubicCoords(vec4 worldPos,vec3 worldNormal,vec3 eyePosition,mat4 reflectionMatrix)
{vec3 viewDir=normalize(worldPos.xyz-eyePosition);vec3 coords=reflect(viewDir,worldNormal);coords=vec3(reflectionMatrix*vec4(coords,0));
#ifdef INVERTCUBICMAP
coords.y*=-1.0;
#endif
return coords;}
vec3 computeCubicLocalCoords(vec4 worldPos,vec3 worldNormal,vec3 eyePosition,mat4 reflectionMatrix,vec3 reflectionSize,vec3 reflectionPosition)
{vec3 viewDir=normalize(worldPos.xyz-eyePosition);vec3 coords=reflect(viewDir,worldNormal);coords=parallaxCorrectNormal(worldPos.xyz,coords,reflectionSize,reflectionPosition);coords=vec3(reflectionMatrix*vec4(coords,0));
#ifdef INVERTCUBICMAP
coords.y*=-1.0;
#endif
return coords;}
vec3 computeProjectionCoords(vec4 worldPos,mat4 view,mat4 reflectionMatrix)
{return vec3(reflectionMatrix*(view*worldPos));}
vec3 computeSkyBoxCoords(vec3 positionW,mat4 reflectionMatrix)
{return vec3(reflectionMatrix*vec4(positionW,1.));}
#ifdef REFLECTION
vec3 computeReflectionCoords(vec4 worldPos,vec3 worldNormal)
{
#ifdef REFLECTIONMAP_MIRROREDEQUIRECTANGULAR_FIXED
vec3 direction=normalize(vDirectionW);return computeMirroredFixedEquirectangularCoords(worldPos,worldNormal,direction);
#endif
#ifdef REFLECTIONMAP_EQUIRECTANGULAR_FIXED
vec3 direction=normalize(vDirectionW);return computeFixedEquirectangularCoords(worldPos,worldNormal,direction);
#endif
#ifdef REFLECTIONMAP_EQUIRECTANGULAR
return computeEquirectangularCoords(worldPos,worldNormal,vEyePosition.xyz,reflectionMatrix);
#endif
#ifdef REFLECTIONMAP_SPHERICAL
return computeSphericalCoords(worldPos,worldNormal,view,reflectionMatrix);
#endif
#ifdef REFLECTIONMAP_PLANAR
return computePlanarCoords(worldPos,worldNormal,vEyePosition.xyz,reflectionMatrix);
#endif
#ifdef REFLECTIONMAP_CUBIC
#ifdef USE_LOCAL_REFLECTIONMAP_CUBIC
return computeCubicLocalCoords(worldPos,worldNormal,vEyePosition.xyz,reflectionMatrix,vReflectionSize,vReflectionPosition);
#else
return computeCubicCoords(worldPos,worldNormal,vEyePosition.xyz,reflectionMatrix);
#endif
#endif
#ifdef REFLECTIONMAP_PROJECTION
return computeProjectionCoords(worldPos,view,reflectionMatrix);
#endif
#ifdef REFLECTIONMAP_SKYBOX
return computeSkyBoxCoords(vPositionUVW,reflectionMatrix);
#endif
#ifdef REFLECTIONMAP_EXPLICIT
return vec3(0,0,0);
#endif
}
#endif

#endif
#ifdef EXPOSURE
uniform float exposureLinear;
#endif
#ifdef CONTRAST
uniform float contrast;
#endif
#ifdef WHITEBALANCE
uniform mat3 whiteBalanceMatrix;
#endif
#if defined(VIGNETTE) || defined(DITHER)
uniform vec2 vInverseScreenSize;
#endif
#ifdef VIGNETTE
uniform vec4 vignetteSettings1;uniform vec4 vignetteSettings2;
#endif
#ifdef COLORCURVES
uniform vec4 vCameraColorCurveNegative;uniform vec4 vCameraColorCurveNeutral;uniform vec4 vCameraColorCurvePositive;
#endif
#ifdef COLORGRADING
#ifdef COLORGRADING3D
uniform highp sampler3D txColorTransform;
#else
uniform sampler2D txColorTransform;
#endif
uniform vec4 colorTransformSettings;
#endif
#ifdef DITHER
uniform float ditherIntensity;
#endif

#if defined(COLORGRADING) && !defined(COLORGRADING3D)
/** 
* Polyfill for SAMPLE_TEXTURE_3D,which is unsupported in WebGL.
* sampler3dSetting.x=textureOffset (0.5/textureSize).
* sampler3dSetting.y=textureSize.
*/
#define inline
vec3 sampleTexture3D(sampler2D colorTransform,vec3 color,vec2 sampler3dSetting)
{float sliceSize=2.0*sampler3dSetting.x; 
#ifdef SAMPLER3DGREENDEPTH
float sliceContinuous=(color.g-sampler3dSetting.x)*sampler3dSetting.y;
#else
float sliceContinuous=(color.b-sampler3dSetting.x)*sampler3dSetting.y;
#endif
float sliceInteger=floor(sliceContinuous);float sliceFraction=sliceContinuous-sliceInteger;
#ifdef SAMPLER3DGREENDEPTH
vec2 sliceUV=color.rb;
#else
vec2 sliceUV=color.rg;
#endif
sliceUV.x*=sliceSize;sliceUV.x+=sliceInteger*sliceSize;sliceUV=saturate(sliceUV);vec4 slice0Color=texture2D(colorTransform,sliceUV);sliceUV.x+=sliceSize;sliceUV=saturate(sliceUV);vec4 slice1Color=texture2D(colorTransform,sliceUV);vec3 result=mix(slice0Color.rgb,slice1Color.rgb,sliceFraction);
#ifdef SAMPLER3DBGRMAP
color.rgb=result.rgb;
#else
color.rgb=result.bgr;
#endif
return color;}
#endif
#if TONEMAPPING==3
const float PBRNeutralStartCompression=0.8-0.04;const float PBRNeutralDesaturation=0.15;vec3 PBRNeutralToneMapping( vec3 color ) {float x=min(color.r,min(color.g,color.b));float offset=x<0.08 ? x-6.25*x*x : 0.04;color-=offset;float peak=max(color.r,max(color.g,color.b));if (peak<PBRNeutralStartCompression) return color;float d=1.-PBRNeutralStartCompression;float newPeak=1.-d*d/(peak+d-PBRNeutralStartCompression);color*=newPeak/peak;float g=1.-1./(PBRNeutralDesaturation*(peak-newPeak)+1.);return mix(color,newPeak*vec3(1,1,1),g);}
#endif
#if TONEMAPPING==2
const mat3 ACESInputMat=mat3(
vec3(0.59719,0.07600,0.02840),
vec3(0.35458,0.90834,0.13383),
vec3(0.04823,0.01566,0.83777)
);const mat3 ACESOutputMat=mat3(
vec3( 1.60475,-0.10208,-0.00327),
vec3(-0.53108, 1.10813,-0.07276),
vec3(-0.07367,-0.00605, 1.07602)
);vec3 RRTAndODTFit(vec3 v)
{vec3 a=v*(v+0.0245786)-0.000090537;vec3 b=v*(0.983729*v+0.4329510)+0.238081;return a/b;}
vec3 ACESFitted(vec3 color)
{color=ACESInputMat*color;color=RRTAndODTFit(color);color=ACESOutputMat*color;color=saturate(color);return color;}
#endif
#define CUSTOM_IMAGEPROCESSINGFUNCTIONS_DEFINITIONS
vec4 applyImageProcessing(vec4 result) {
#define CUSTOM_IMAGEPROCESSINGFUNCTIONS_UPDATERESULT_ATSTART
#ifdef WHITEBALANCE
result.rgb=whiteBalanceMatrix*result.rgb;result.rgb=max(result.rgb,0.0);
#endif
#ifdef EXPOSURE
result.rgb*=exposureLinear;
#endif
#ifdef VIGNETTE
vec2 viewportXY=gl_FragCoord.xy*vInverseScreenSize;viewportXY=viewportXY*2.0-1.0;vec3 vignetteXY1=vec3(viewportXY*vignetteSettings1.xy+vignetteSettings1.zw,1.0);float vignetteTerm=dot(vignetteXY1,vignetteXY1);float vignette=pow(vignetteTerm,vignetteSettings2.w);vec3 vignetteColor=vignetteSettings2.rgb;
#ifdef VIGNETTEBLENDMODEMULTIPLY
vec3 vignetteColorMultiplier=mix(vignetteColor,vec3(1,1,1),vignette);result.rgb*=vignetteColorMultiplier;
#endif
#ifdef VIGNETTEBLENDMODEOPAQUE
result.rgb=mix(vignetteColor,result.rgb,vignette);
#endif
#endif
#if TONEMAPPING==3
result.rgb=PBRNeutralToneMapping(result.rgb);
#elif TONEMAPPING==2
result.rgb=ACESFitted(result.rgb);
#elif TONEMAPPING==1
const float tonemappingCalibration=1.590579;result.rgb=1.0-exp2(-tonemappingCalibration*result.rgb);
#endif
result.rgb=toGammaSpace(result.rgb);result.rgb=saturate(result.rgb);
#ifdef CONTRAST
vec3 resultHighContrast=result.rgb*result.rgb*(3.0-2.0*result.rgb);if (contrast<1.0) {result.rgb=mix(vec3(0.5,0.5,0.5),result.rgb,contrast);} else {result.rgb=mix(result.rgb,resultHighContrast,contrast-1.0);}
result.rgb=max(result.rgb,0.);
#endif
#ifdef COLORGRADING
vec3 colorTransformInput=result.rgb*colorTransformSettings.xxx+colorTransformSettings.yyy;
#ifdef COLORGRADING3D
vec3 colorTransformOutput=texture(txColorTransform,colorTransformInput).rgb;
#else
vec3 colorTransformOutput=sampleTexture3D(txColorTransform,colorTransformInput,colorTransformSettings.yz).rgb;
#endif
result.rgb=mix(result.rgb,colorTransformOutput,colorTransformSettings.www);
#endif
#ifdef COLORCURVES
float luma=getLuminance(result.rgb);vec2 curveMix=clamp(vec2(luma*3.0-1.5,luma*-3.0+1.5),vec2(0.0),vec2(1.0));vec4 colorCurve=vCameraColorCurveNeutral+curveMix.x*vCameraColorCurvePositive-curveMix.y*vCameraColorCurveNegative;result.rgb*=colorCurve.rgb;result.rgb=mix(vec3(luma),result.rgb,colorCurve.a);
#endif
#ifdef DITHER
float rand=getRand(gl_FragCoord.xy*vInverseScreenSize);float dither=mix(-ditherIntensity,ditherIntensity,rand);result.rgb=saturate(result.rgb+vec3(dither));
#endif
#define CUSTOM_IMAGEPROCESSINGFUNCTIONS_UPDATERESULT_ATEND
return result;}
#if TEXTURE_REPETITION_MODE>0
vec4 _texRepHash4(vec2 p) {return fract(sin(vec4(
1.0+dot(p,vec2(37.0,17.0)),
2.0+dot(p,vec2(11.0,47.0)),
3.0+dot(p,vec2(41.0,29.0)),
4.0+dot(p,vec2(23.0,31.0))
))*103.0);}
#endif
#if TEXTURE_REPETITION_MODE==1
vec4 _texRepSample(sampler2D samp,vec2 uv) {float k=texture2D(samp,0.005*uv).x;float index=k*8.0;float f=fract(index);float i=floor(index+0.5);float ib=floor(index);f=min(f,1.0-f)*2.0;vec2 offa=sin(vec2(3.0,7.0)*i);vec2 offb=sin(vec2(3.0,7.0)*ib);vec2 dx=dFdx(uv);vec2 dy=dFdy(uv);vec4 cola=textureGrad(samp,uv+0.3*offa,dx,dy);vec4 colb=textureGrad(samp,uv+0.3*offb,dx,dy);float colSum=cola.x+cola.y+cola.z-colb.x-colb.y-colb.z;return mix(cola,colb,smoothstep(0.2,0.8,f-0.1*colSum));}
#elif TEXTURE_REPETITION_MODE==2
#ifndef TEXTURE_REPETITION_M_PI
#define TEXTURE_REPETITION_M_PI 3.14159265358979
#endif
vec2 _texRepHexHash(vec2 p) {vec2 r=mat2(127.1,269.5,311.7,183.3)*p;return fract(sin(r)*43758.5453);}
void _texRepTriangleGrid(
out float w1,out float w2,out float w3,
out ivec2 vertex1,out ivec2 vertex2,out ivec2 vertex3,
vec2 st
) {st*=2.0*sqrt(3.0);mat2 gridToSkewedGrid=mat2(1.0,0.0,-0.57735027,1.15470054);vec2 skewedCoord=gridToSkewedGrid*st;ivec2 baseId=ivec2(floor(skewedCoord));vec3 temp=vec3(fract(skewedCoord),0.0);temp.z=1.0-temp.x-temp.y;float s=step(0.0,-temp.z);float s2=2.0*s-1.0;w1=-temp.z*s2;w2=s-temp.y*s2;w3=s-temp.x*s2;vertex1=baseId+ivec2(int(s),int(s));vertex2=baseId+ivec2(int(s),int(1.0-s));vertex3=baseId+ivec2(int(1.0-s),int(s));}
vec2 _texRepMakeCenST(ivec2 Vertex) {mat2 invSkewMat=mat2(1.0,0.0,0.5,1.0/1.15470054);return (invSkewMat*vec2(Vertex))/(2.0*sqrt(3.0));}
mat2 _texRepLoadRot2x2(ivec2 idx,float rotStr) {float angle=float(abs(idx.x*idx.y)+abs(idx.x+idx.y))+TEXTURE_REPETITION_M_PI;angle=mod(angle,2.0*TEXTURE_REPETITION_M_PI);if (angle<0.0) angle+=2.0*TEXTURE_REPETITION_M_PI;if (angle>TEXTURE_REPETITION_M_PI) angle-=TEXTURE_REPETITION_M_PI;angle*=rotStr;float cs=cos(angle);float si=sin(angle);return mat2(cs,si,-si,cs);}
vec3 _texRepGain3(vec3 x,float r) {float k=log(1.0-r)/log(0.5);vec3 s=2.0*step(0.5,x);vec3 m=2.0*(1.0-s);vec3 res=0.5*s+0.25*m*pow(max(vec3(0.0),s+x*m),vec3(k));return res/(res.x+res.y+res.z);}
vec4 _texRepSample(sampler2D samp,vec2 uv) {float rotStrength=vTextureRepetitionHexTilingParams.x;float fallOffContrast=vTextureRepetitionHexTilingParams.y;float expVal=vTextureRepetitionHexTilingParams.z;float r=vTextureRepetitionHexTilingParams.w;vec2 dSTdx=dFdx(uv);vec2 dSTdy=dFdy(uv);float w1,w2,w3;ivec2 vertex1,vertex2,vertex3;_texRepTriangleGrid(w1,w2,w3,vertex1,vertex2,vertex3,uv);mat2 rot1=_texRepLoadRot2x2(vertex1,rotStrength);mat2 rot2=_texRepLoadRot2x2(vertex2,rotStrength);mat2 rot3=_texRepLoadRot2x2(vertex3,rotStrength);vec2 cen1=_texRepMakeCenST(vertex1);vec2 cen2=_texRepMakeCenST(vertex2);vec2 cen3=_texRepMakeCenST(vertex3);vec2 st1=(uv-cen1)*rot1+cen1+_texRepHexHash(vec2(vertex1));vec2 st2=(uv-cen2)*rot2+cen2+_texRepHexHash(vec2(vertex2));vec2 st3=(uv-cen3)*rot3+cen3+_texRepHexHash(vec2(vertex3));vec4 c1=textureGrad(samp,st1,dSTdx*rot1,dSTdy*rot1);vec4 c2=textureGrad(samp,st2,dSTdx*rot2,dSTdy*rot2);vec4 c3=textureGrad(samp,st3,dSTdx*rot3,dSTdy*rot3);vec3 Lw=vec3(0.299,0.587,0.114);vec3 Dw=vec3(dot(c1.rgb,Lw),dot(c2.rgb,Lw),dot(c3.rgb,Lw));Dw=mix(vec3(1.0),Dw,fallOffContrast);vec3 W=Dw*pow(vec3(w1,w2,w3),vec3(expVal));W/=(W.x+W.y+W.z);if (r != 0.5) {W=_texRepGain3(W,r);}
return W.x*c1+W.y*c2+W.z*c3;}
#elif TEXTURE_REPETITION_MODE==3
vec4 _texRepSample(sampler2D samp,vec2 uv) {vec2 iuv=floor(uv);vec2 fuv=fract(uv);vec4 ofa=_texRepHash4(iuv+vec2(0.0,0.0));vec4 ofb=_texRepHash4(iuv+vec2(1.0,0.0));vec4 ofc=_texRepHash4(iuv+vec2(0.0,1.0));vec4 ofd=_texRepHash4(iuv+vec2(1.0,1.0));vec2 dx=dFdx(uv);vec2 dy=dFdy(uv);ofa.zw=sign(ofa.zw-0.5);ofb.zw=sign(ofb.zw-0.5);ofc.zw=sign(ofc.zw-0.5);ofd.zw=sign(ofd.zw-0.5);vec2 uva=uv*ofa.zw+ofa.xy; vec2 ddxa=dx*ofa.zw; vec2 ddya=dy*ofa.zw;vec2 uvb=uv*ofb.zw+ofb.xy; vec2 ddxb=dx*ofb.zw; vec2 ddyb=dy*ofb.zw;vec2 uvc=uv*ofc.zw+ofc.xy; vec2 ddxc=dx*ofc.zw; vec2 ddyc=dy*ofc.zw;vec2 uvd=uv*ofd.zw+ofd.xy; vec2 ddxd=dx*ofd.zw; vec2 ddyd=dy*ofd.zw;vec2 b=smoothstep(0.25,0.75,fuv);return mix(
mix(textureGrad(samp,uva,ddxa,ddya),textureGrad(samp,uvb,ddxb,ddyb),b.x),
mix(textureGrad(samp,uvc,ddxc,ddyc),textureGrad(samp,uvd,ddxd,ddyd),b.x),
b.y
);}
#elif TEXTURE_REPETITION_MODE==4
vec4 _texRepSample(sampler2D samp,vec2 uv) {vec2 p=floor(uv);vec2 f=fract(uv);vec2 dx=dFdx(uv);vec2 dy=dFdy(uv);vec4 va=vec4(0.0);float wt=0.0;float w2=0.0;for (int j=-1; j<=1; j++) {for (int i=-1; i<=1; i++) {vec2 g=vec2(float(i),float(j));vec4 o=_texRepHash4(p+g);vec2 r=g-f+o.xy;float d=dot(r,r);float w=exp(-5.0*d);vec4 c=textureGrad(samp,uv+o.zw,dx,dy);va+=w*c;wt+=w;w2+=w*w;}}
float mean=0.3;vec4 res=mean+(va-wt*mean)/sqrt(w2);return mix(va/wt,res,0.4);}
#endif
#if TEXTURE_REPETITION_MODE>0
#define TEXRD(s,uv) _texRepSample(s,uv)
#else
#define TEXRD(s,uv) texture2D(s,uv)
#endif
#define TEXRD_DEFINED

#ifndef TEXRD_DEFINED
#define TEXRD(s,uv) texture2D(s,uv)
#define TEXRD_DEFINED
#endif
#if defined(BUMP) || defined(BENTNORMAL) || defined(CLEARCOAT_BUMP) || defined(ANISOTROPIC) || defined(DETAIL)
#if defined(TANGENT) && defined(NORMAL)
varying mat3 vTBN;
#endif
#ifdef OBJECTSPACE_NORMALMAP
uniform mat4 normalMatrix;
#if defined(WEBGL2) || defined(WEBGPU)
mat4 toNormalMatrix(mat4 wMatrix)
{mat4 ret=inverse(wMatrix);ret=transpose(ret);ret[0][3]=0.;ret[1][3]=0.;ret[2][3]=0.;ret[3]=vec4(0.,0.,0.,1.);return ret;}
#else
mat4 toNormalMatrix(mat4 m)
{float
a00=m[0][0],a01=m[0][1],a02=m[0][2],a03=m[0][3],
a10=m[1][0],a11=m[1][1],a12=m[1][2],a13=m[1][3],
a20=m[2][0],a21=m[2][1],a22=m[2][2],a23=m[2][3],
a30=m[3][0],a31=m[3][1],a32=m[3][2],a33=m[3][3],
b00=a00*a11-a01*a10,
b01=a00*a12-a02*a10,
b02=a00*a13-a03*a10,
b03=a01*a12-a02*a11,
b04=a01*a13-a03*a11,
b05=a02*a13-a03*a12,
b06=a20*a31-a21*a30,
b07=a20*a32-a22*a30,
b08=a20*a33-a23*a30,
b09=a21*a32-a22*a31,
b10=a21*a33-a23*a31,
b11=a22*a33-a23*a32,
det=b00*b11-b01*b10+b02*b09+b03*b08-b04*b07+b05*b06;mat4 mi=mat4(
a11*b11-a12*b10+a13*b09,
a02*b10-a01*b11-a03*b09,
a31*b05-a32*b04+a33*b03,
a22*b04-a21*b05-a23*b03,
a12*b08-a10*b11-a13*b07,
a00*b11-a02*b08+a03*b07,
a32*b02-a30*b05-a33*b01,
a20*b05-a22*b02+a23*b01,
a10*b10-a11*b08+a13*b06,
a01*b08-a00*b10-a03*b06,
a30*b04-a31*b02+a33*b00,
a21*b02-a20*b04-a23*b00,
a11*b07-a10*b09-a12*b06,
a00*b09-a01*b07+a02*b06,
a31*b01-a30*b03-a32*b00,
a20*b03-a21*b01+a22*b00)/det;return mat4(mi[0][0],mi[1][0],mi[2][0],mi[3][0],
mi[0][1],mi[1][1],mi[2][1],mi[3][1],
mi[0][2],mi[1][2],mi[2][2],mi[3][2],
mi[0][3],mi[1][3],mi[2][3],mi[3][3]);}
#endif
#endif
vec3 perturbNormalBase(mat3 cotangentFrame,vec3 normal,float scale)
{
#ifdef NORMALXYSCALE
normal=normalize(normal*vec3(scale,scale,1.0));
#endif
return normalize(cotangentFrame*normal);}
vec3 perturbNormal(mat3 cotangentFrame,vec3 textureSample,float scale)
{return perturbNormalBase(cotangentFrame,textureSample*2.0-1.0,scale);}
mat3 cotangent_frame(vec3 normal,vec3 p,vec2 uv,vec2 tangentSpaceParams)
{vec3 dp1=dFdx(p);vec3 dp2=dFdy(p);vec2 duv1=dFdx(uv);vec2 duv2=dFdy(uv);vec3 dp2perp=cross(dp2,normal);vec3 dp1perp=cross(normal,dp1);vec3 tangent=dp2perp*duv1.x+dp1perp*duv2.x;vec3 bitangent=dp2perp*duv1.y+dp1perp*duv2.y;tangent*=tangentSpaceParams.x;bitangent*=tangentSpaceParams.y;float det=max(dot(tangent,tangent),dot(bitangent,bitangent));float invmax=det==0.0 ? 0.0 : inversesqrt(det);return mat3(tangent*invmax,bitangent*invmax,normal);}
#endif

#if defined(BUMP)
#ifdef BUMP
#if BUMPDIRECTUV==1
#define vBumpUV vMainUV1
#elif BUMPDIRECTUV==2
#define vBumpUV vMainUV2
#elif BUMPDIRECTUV==3
#define vBumpUV vMainUV3
#elif BUMPDIRECTUV==4
#define vBumpUV vMainUV4
#elif BUMPDIRECTUV==5
#define vBumpUV vMainUV5
#elif BUMPDIRECTUV==6
#define vBumpUV vMainUV6
#else
varying vec2 vBumpUV;
#endif
uniform sampler2D bumpSampler;
#endif

#endif
#if defined(DETAIL)
#ifdef DETAIL
#if DETAILDIRECTUV==1
#define vDetailUV vMainUV1
#elif DETAILDIRECTUV==2
#define vDetailUV vMainUV2
#elif DETAILDIRECTUV==3
#define vDetailUV vMainUV3
#elif DETAILDIRECTUV==4
#define vDetailUV vMainUV4
#elif DETAILDIRECTUV==5
#define vDetailUV vMainUV5
#elif DETAILDIRECTUV==6
#define vDetailUV vMainUV6
#else
varying vec2 vDetailUV;
#endif
uniform sampler2D detailSampler;
#endif

#endif
#if defined(BUMP) && defined(PARALLAX)
const float minSamples=4.;const float maxSamples=15.;const int iMaxSamples=15;vec2 parallaxOcclusion(vec3 vViewDirCoT,vec3 vNormalCoT,vec2 texCoord,float parallaxScale) {float parallaxLimit=length(vViewDirCoT.xy)/vViewDirCoT.z;parallaxLimit*=parallaxScale;vec2 vOffsetDir=normalize(vViewDirCoT.xy);vec2 vMaxOffset=vOffsetDir*parallaxLimit;float numSamples=maxSamples+(dot(vViewDirCoT,vNormalCoT)*(minSamples-maxSamples));float stepSize=1.0/numSamples;float currRayHeight=1.0;vec2 vCurrOffset=vec2(0,0);vec2 vLastOffset=vec2(0,0);float lastSampledHeight=1.0;float currSampledHeight=1.0;bool keepWorking=true;for (int i=0; i<iMaxSamples; i++)
{currSampledHeight=texture2D(bumpSampler,texCoord+vCurrOffset).w;if (!keepWorking)
{}
else if (currSampledHeight>currRayHeight)
{float delta1=currSampledHeight-currRayHeight;float delta2=(currRayHeight+stepSize)-lastSampledHeight;float ratio=delta1/(delta1+delta2);vCurrOffset=(ratio)* vLastOffset+(1.0-ratio)*vCurrOffset;keepWorking=false;}
else
{currRayHeight-=stepSize;vLastOffset=vCurrOffset;
#ifdef PARALLAX_RHS
vCurrOffset-=stepSize*vMaxOffset;
#else
vCurrOffset+=stepSize*vMaxOffset;
#endif
lastSampledHeight=currSampledHeight;}}
return vCurrOffset;}
vec2 parallaxOffset(vec3 viewDir,float heightScale)
{float height=texture2D(bumpSampler,vBumpUV).w;vec2 texCoordOffset=heightScale*viewDir.xy*height;
#ifdef PARALLAX_RHS
return texCoordOffset;
#else
return -texCoordOffset;
#endif
}
#endif

#ifdef CLIPPLANE
varying float fClipDistance;
#endif
#ifdef CLIPPLANE2
varying float fClipDistance2;
#endif
#ifdef CLIPPLANE3
varying float fClipDistance3;
#endif
#ifdef CLIPPLANE4
varying float fClipDistance4;
#endif
#ifdef CLIPPLANE5
varying float fClipDistance5;
#endif
#ifdef CLIPPLANE6
varying float fClipDistance6;
#endif

#ifdef LOGARITHMICDEPTH
uniform float logarithmicDepthConstant;varying float vFragmentDepth;
#endif

#ifdef FOG
#define FOGMODE_NONE 0.
#define FOGMODE_EXP 1.
#define FOGMODE_EXP2 2.
#define FOGMODE_LINEAR 3.
#define E 2.71828
uniform vec4 vFogInfos;uniform vec3 vFogColor;varying vec3 vFogDistance;float CalcFogFactor()
{float fogCoeff=1.0;float fogStart=vFogInfos.y;float fogEnd=vFogInfos.z;float fogDensity=vFogInfos.w;float fogDistance=length(vFogDistance);if (FOGMODE_LINEAR==vFogInfos.x)
{fogCoeff=(fogEnd-fogDistance)/(fogEnd-fogStart);}
else if (FOGMODE_EXP==vFogInfos.x)
{fogCoeff=1.0/pow(E,fogDistance*fogDensity);}
else if (FOGMODE_EXP2==vFogInfos.x)
{fogCoeff=1.0/pow(E,fogDistance*fogDistance*fogDensity*fogDensity);}
return clamp(fogCoeff,0.0,1.0);}
#endif

#define CUSTOM_FRAGMENT_DEFINITIONS
void main(void) {
#define CUSTOM_FRAGMENT_MAIN_BEGIN
#if defined(CLIPPLANE) || defined(CLIPPLANE2) || defined(CLIPPLANE3) || defined(CLIPPLANE4) || defined(CLIPPLANE5) || defined(CLIPPLANE6)
if (false) {}
#endif
#ifdef CLIPPLANE
else if (fClipDistance>0.0)
{discard;}
#endif
#ifdef CLIPPLANE2
else if (fClipDistance2>0.0)
{discard;}
#endif
#ifdef CLIPPLANE3
else if (fClipDistance3>0.0)
{discard;}
#endif
#ifdef CLIPPLANE4
else if (fClipDistance4>0.0)
{discard;}
#endif
#ifdef CLIPPLANE5
else if (fClipDistance5>0.0)
{discard;}
#endif
#ifdef CLIPPLANE6
else if (fClipDistance6>0.0)
{discard;}
#endif

vec3 viewDirectionW=normalize(vEyePosition.xyz-vPositionW);vec4 baseColor=vec4(1.,1.,1.,1.);vec3 diffuseColor=vDiffuseColor.rgb;float alpha=vDiffuseColor.a;
#ifdef NORMAL
vec3 normalW=normalize(vNormalW);
#else
vec3 normalW=normalize(cross(dFdx(vPositionW),dFdy(vPositionW)))*vEyePosition.w;
#endif
vec2 uvOffset=vec2(0.0,0.0);
#if defined(BUMP) || defined(PARALLAX) || defined(DETAIL)
#ifdef NORMALXYSCALE
float normalScale=1.0;
#elif defined(BUMP)
float normalScale=vBumpInfos.y;
#else
float normalScale=1.0;
#endif
#if defined(TANGENT) && defined(NORMAL)
mat3 TBN=vTBN;
#elif defined(BUMP)
vec2 TBNUV=gl_FrontFacing ? vBumpUV : -vBumpUV;mat3 TBN=cotangent_frame(normalW*normalScale,vPositionW,TBNUV,vTangentSpaceParams);
#else
vec2 TBNUV=gl_FrontFacing ? vDetailUV : -vDetailUV;mat3 TBN=cotangent_frame(normalW*normalScale,vPositionW,TBNUV,vec2(1.,1.));
#endif
#elif defined(ANISOTROPIC)
#if defined(TANGENT) && defined(NORMAL)
mat3 TBN=vTBN;
#else
vec2 TBNUV=gl_FrontFacing ? vMainUV1 : -vMainUV1;mat3 TBN=cotangent_frame(normalW,vPositionW,TBNUV,vec2(1.,1.));
#endif
#endif
#ifdef PARALLAX
mat3 invTBN=transposeMat3(TBN);
#ifdef PARALLAXOCCLUSION
uvOffset=parallaxOcclusion(invTBN*-viewDirectionW,invTBN*normalW,vBumpUV,vBumpInfos.z);
#else
uvOffset=parallaxOffset(invTBN*viewDirectionW,vBumpInfos.z);
#endif
#endif
#ifdef DETAIL
vec4 detailColor=texture2D(detailSampler,vDetailUV+uvOffset);vec2 detailNormalRG=detailColor.wy*2.0-1.0;float detailNormalB=sqrt(1.-saturate(dot(detailNormalRG,detailNormalRG)));vec3 detailNormal=vec3(detailNormalRG,detailNormalB);
#endif
#ifdef BUMP
#ifdef OBJECTSPACE_NORMALMAP
#define CUSTOM_FRAGMENT_BUMP_FRAGMENT
normalW=normalize(TEXRD(bumpSampler,vBumpUV).xyz *2.0-1.0);normalW=normalize(mat3(normalMatrix)*normalW);
#elif !defined(DETAIL)
normalW=perturbNormal(TBN,TEXRD(bumpSampler,vBumpUV+uvOffset).xyz,vBumpInfos.y);
#else
vec3 bumpNormal=TEXRD(bumpSampler,vBumpUV+uvOffset).xyz*2.0-1.0;
#if DETAIL_NORMALBLENDMETHOD==0 
detailNormal.xy*=vDetailInfos.z;vec3 blendedNormal=normalize(vec3(bumpNormal.xy+detailNormal.xy,bumpNormal.z*detailNormal.z));
#elif DETAIL_NORMALBLENDMETHOD==1 
detailNormal.xy*=vDetailInfos.z;bumpNormal+=vec3(0.0,0.0,1.0);detailNormal*=vec3(-1.0,-1.0,1.0);vec3 blendedNormal=bumpNormal*dot(bumpNormal,detailNormal)/bumpNormal.z-detailNormal;
#endif
normalW=perturbNormalBase(TBN,blendedNormal,vBumpInfos.y);
#endif
#elif defined(DETAIL)
detailNormal.xy*=vDetailInfos.z;normalW=perturbNormalBase(TBN,detailNormal,vDetailInfos.z);
#endif

#ifdef TWOSIDEDLIGHTING
normalW=gl_FrontFacing ? normalW : -normalW;
#endif
#ifdef DIFFUSE
baseColor=TEXRD(diffuseSampler,vDiffuseUV+uvOffset);
#if defined(ALPHATEST) && !defined(ALPHATEST_AFTERALLALPHACOMPUTATIONS)
if (baseColor.a<alphaCutOff)
discard;
#endif
#ifdef ALPHAFROMDIFFUSE
alpha*=baseColor.a;
#endif
#define CUSTOM_FRAGMENT_UPDATE_ALPHA
baseColor.rgb*=vDiffuseInfos.y;
#endif
#if defined(DECAL) && !defined(DECAL_AFTER_DETAIL)
vec4 decalColor=texture2D(decalSampler,vDecalUV+uvOffset);
#ifdef DECAL
#ifdef _GAMMADECAL_NOTUSED_
decalColor.rgb=toLinearSpace(decalColor.rgb);
#endif
#ifdef DECAL_SMOOTHALPHA
decalColor.a*=decalColor.a;
#endif
baseColor.rgb=mix(baseColor.rgb,decalColor.rgb,decalColor.a);
#endif

#endif
#ifdef DEPTHPREPASS
#ifdef OPACITY
vec4 opacityMap=TEXRD(opacitySampler,vOpacityUV+uvOffset);
#ifdef OPACITYRGB
opacityMap.rgb=opacityMap.rgb*vec3(0.3,0.59,0.11);alpha*=(opacityMap.x+opacityMap.y+opacityMap.z)* vOpacityInfos.y;
#else
alpha*=opacityMap.a*vOpacityInfos.y;
#endif
#endif
#if defined(VERTEXALPHA) || defined(INSTANCESCOLOR) && defined(INSTANCES)
alpha*=vColor.a;
#endif
#ifdef OPACITYFRESNEL
float opacityFresnelTerm=computeFresnelTerm(viewDirectionW,normalW,opacityParts.z,opacityParts.w);alpha+=opacityParts.x*(1.0-opacityFresnelTerm)+opacityFresnelTerm*opacityParts.y;
#endif
#ifdef ALPHATEST
#ifdef ALPHATEST_AFTERALLALPHACOMPUTATIONS
if (alpha<alphaCutOff)
discard;
#endif
#ifndef ALPHABLEND
alpha=1.0;
#endif
#endif

#endif
#ifdef DEPTHPREPASS
gl_FragColor=vec4(0.,0.,0.,1.0);return;
#endif

#if defined(VERTEXCOLOR) || defined(INSTANCESCOLOR) && defined(INSTANCES)
baseColor.rgb*=vColor.rgb;
#endif
#ifdef DETAIL
baseColor.rgb=baseColor.rgb*2.0*mix(0.5,detailColor.r,vDetailInfos.y);
#endif
#if defined(DECAL) && defined(DECAL_AFTER_DETAIL)
vec4 decalColor=texture2D(decalSampler,vDecalUV+uvOffset);
#ifdef DECAL
#ifdef _GAMMADECAL_NOTUSED_
decalColor.rgb=toLinearSpace(decalColor.rgb);
#endif
#ifdef DECAL_SMOOTHALPHA
decalColor.a*=decalColor.a;
#endif
baseColor.rgb=mix(baseColor.rgb,decalColor.rgb,decalColor.a);
#endif

#endif
#define CUSTOM_FRAGMENT_UPDATE_DIFFUSE
vec3 baseAmbientColor=vec3(1.,1.,1.);
#ifdef AMBIENT
baseAmbientColor=TEXRD(ambientSampler,vAmbientUV+uvOffset).rgb*vAmbientInfos.y;
#endif
#define CUSTOM_FRAGMENT_BEFORE_LIGHTS
float glossiness=vSpecularColor.a;vec3 specularColor=vSpecularColor.rgb;
#ifdef SPECULARTERM
#ifdef SPECULAR
vec4 specularMapColor=TEXRD(specularSampler,vSpecularUV+uvOffset);specularColor=specularMapColor.rgb;
#ifdef GLOSSINESS
glossiness=glossiness*specularMapColor.a;
#endif
#endif
#endif
vec3 diffuseBase=vec3(0.,0.,0.);lightingInfo info;
#ifdef SPECULARTERM
vec3 specularBase=vec3(0.,0.,0.);
#endif
float shadow=1.;float aggShadow=0.;float numLights=0.;
#ifdef LIGHTMAP
vec4 lightmapColor=TEXRD(lightmapSampler,vLightmapUV+uvOffset);
#ifdef RGBDLIGHTMAP
lightmapColor.rgb=fromRGBD(lightmapColor);
#endif
lightmapColor.rgb*=vLightmapInfos.y;
#endif
#ifdef LIGHT0
#if defined(SHADOWONLY) || defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED0) && defined(LIGHTMAPNOSPECULAR0)
#else
vec4 diffuse0=vLightDiffuse0;
#define CUSTOM_LIGHT0_COLOR 
#if defined(PBR) && defined(CLUSTLIGHT0) && defined(CLUSTLIGHT_BATCH) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData0,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(
lightDataTexture0,
tileMaskTexture0,
vLightData0,
ivec2(vSliceRanges0[sliceIndex]),
viewDirectionW,
normalW,
vPositionW,
surfaceAlbedo,
reflectivityOut
#ifdef IRIDESCENCE
,iridescenceIntensity
#endif
#ifdef SS_TRANSLUCENCY
,subSurfaceOut
#endif
#ifdef SPECULARTERM
,AARoughnessFactors.x
#endif
#ifdef ANISOTROPIC
,anisotropicOut
#endif
#ifdef SHEEN
,sheenOut
#endif
#ifdef CLEARCOAT
,clearcoatOut
#endif
);}
#elif defined(PBR)
#ifdef SPOTLIGHT0
preInfo=computePointAndSpotPreLightingInfo(vLightData0,viewDirectionW,normalW,vPositionW);
#elif defined(POINTLIGHT0)
preInfo=computePointAndSpotPreLightingInfo(vLightData0,viewDirectionW,normalW,vPositionW);
#elif defined(HEMILIGHT0)
preInfo=computeHemisphericPreLightingInfo(vLightData0,viewDirectionW,normalW);
#elif defined(DIRLIGHT0)
preInfo=computeDirectionalPreLightingInfo(vLightData0,viewDirectionW,normalW);
#elif defined(AREALIGHT0) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE0)
preInfo=computeAreaPreLightingInfoWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture0,viewDirectionW,normalW,vPositionW,vLightData0,vLightWidth0.xyz,vLightHeight0.xyz,roughness);
#else
preInfo=computeAreaPreLightingInfo(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData0,vLightWidth0.xyz,vLightHeight0.xyz,roughness);
#endif
#endif
preInfo.NdotV=NdotV;
#ifdef SPOTLIGHT0
#ifdef LIGHT_FALLOFF_GLTF0
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff0.y);
#ifdef IESLIGHTTEXTURE0
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection0.xyz,preInfo.L,iesLightTexture0);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_GLTF(vLightDirection0.xyz,preInfo.L,vLightFalloff0.z,vLightFalloff0.w);
#endif
#elif defined(LIGHT_FALLOFF_PHYSICAL0)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#ifdef IESLIGHTTEXTURE0
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection0.xyz,preInfo.L,iesLightTexture0);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Physical(vLightDirection0.xyz,preInfo.L,vLightDirection0.w);
#endif
#elif defined(LIGHT_FALLOFF_STANDARD0)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff0.x);
#ifdef IESLIGHTTEXTURE0
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection0.xyz,preInfo.L,iesLightTexture0);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Standard(vLightDirection0.xyz,preInfo.L,vLightDirection0.w,vLightData0.w);
#endif
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff0.x,vLightFalloff0.y);
#ifdef IESLIGHTTEXTURE0
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection0.xyz,preInfo.L,iesLightTexture0);
#else
preInfo.attenuation*=computeDirectionalLightFalloff(vLightDirection0.xyz,preInfo.L,vLightDirection0.w,vLightData0.w,vLightFalloff0.z,vLightFalloff0.w);
#endif
#endif
#elif defined(POINTLIGHT0)
#ifdef LIGHT_FALLOFF_GLTF0
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff0.y);
#elif defined(LIGHT_FALLOFF_PHYSICAL0)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#elif defined(LIGHT_FALLOFF_STANDARD0)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff0.x);
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff0.x,vLightFalloff0.y);
#endif
#else
preInfo.attenuation=1.0;
#endif
#if defined(HEMILIGHT0)
preInfo.roughness=roughness;
#elif defined(AREALIGHT0) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
preInfo.roughness=roughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(roughness,vLightSpecular0.a,preInfo.lightDistance);
#endif
preInfo.diffuseRoughness=diffuseRoughness;preInfo.surfaceAlbedo=surfaceAlbedo;
#ifdef IRIDESCENCE
preInfo.iridescenceIntensity=iridescenceIntensity;
#endif
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission=vec3(0.0);
#endif
#ifdef HEMILIGHT0
info.diffuse=computeHemisphericDiffuseLighting(preInfo,diffuse0.rgb,vLightGround0);
#elif defined(AREALIGHT0) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.diffuse=computeAreaDiffuseLighting(preInfo,diffuse0.rgb);
#elif defined(SS_TRANSLUCENCY)
#ifndef SS_TRANSLUCENCY_LEGACY
info.diffuse=computeDiffuseLighting(preInfo,diffuse0.rgb)*(1.0-subSurfaceOut.translucencyIntensity);info.diffuseTransmission=computeDiffuseTransmittedLighting(preInfo,diffuse0.rgb,subSurfaceOut.transmittance); 
#else
info.diffuse=computeDiffuseTransmittedLighting(preInfo,diffuse0.rgb,subSurfaceOut.transmittance);
#endif
#else
info.diffuse=computeDiffuseLighting(preInfo,diffuse0.rgb);
#endif
#ifdef SPECULARTERM
#if defined(AREALIGHT0) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.specular=computeAreaSpecularLighting(preInfo,vLightSpecular0.rgb,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#else
#if (CONDUCTOR_SPECULAR_MODEL==CONDUCTOR_SPECULAR_MODEL_OPENPBR)
{vec3 metalFresnel=reflectivityOut.specularWeight*getF82Specular(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90,reflectivityOut.roughness);vec3 dielectricFresnel=fresnelSchlickGGX(preInfo.VdotH,reflectivityOut.dielectricColorF0,reflectivityOut.colorReflectanceF90);coloredFresnel=mix(dielectricFresnel,metalFresnel,reflectivityOut.metallic);}
#else
coloredFresnel=fresnelSchlickGGX(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#endif
#ifndef LEGACY_SPECULAR_ENERGY_CONSERVATION
{float NdotH=dot(normalW,preInfo.H);vec3 fresnel=fresnelSchlickGGX(NdotH,vec3(reflectanceF0),specularEnvironmentR90);info.diffuse*=(vec3(1.0)-fresnel);}
#endif
#ifdef ANISOTROPIC
info.specular=computeAnisotropicSpecularLighting(preInfo,viewDirectionW,normalW,anisotropicOut.anisotropicTangent,anisotropicOut.anisotropicBitangent,anisotropicOut.anisotropy,clearcoatOut.specularEnvironmentR0,specularEnvironmentR90,AARoughnessFactors.x,diffuse0.rgb);
#else
info.specular=computeSpecularLighting(preInfo,normalW,clearcoatOut.specularEnvironmentR0,coloredFresnel,AARoughnessFactors.x,diffuse0.rgb);
#endif
#endif
#endif
#ifndef AREALIGHT0
#ifdef SHEEN
#ifdef SHEEN_LINKWITHALBEDO
preInfo.roughness=sheenOut.sheenIntensity;
#else
#ifdef HEMILIGHT0
preInfo.roughness=sheenOut.sheenRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(sheenOut.sheenRoughness,vLightSpecular0.a,preInfo.lightDistance);
#endif
#endif
info.sheen=computeSheenLighting(preInfo,normalW,sheenOut.sheenColor,specularEnvironmentR90,AARoughnessFactors.x,diffuse0.rgb);
#endif
#ifdef CLEARCOAT
#ifdef HEMILIGHT0
preInfo.roughness=clearcoatOut.clearCoatRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(clearcoatOut.clearCoatRoughness,vLightSpecular0.a,preInfo.lightDistance);
#endif
info.clearCoat=computeClearCoatLighting(preInfo,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatAARoughnessFactors.x,clearcoatOut.clearCoatIntensity,diffuse0.rgb);
#ifdef CLEARCOAT_TINT
absorption=computeClearCoatLightingAbsorption(clearcoatOut.clearCoatNdotVRefract,preInfo.L,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatColor,clearcoatOut.clearCoatThickness,clearcoatOut.clearCoatIntensity);info.diffuse*=absorption;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=absorption;
#endif
#ifdef SPECULARTERM
info.specular*=absorption;
#endif
#endif
info.diffuse*=info.clearCoat.w;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=info.clearCoat.w;
#endif
#ifdef SPECULARTERM
info.specular*=info.clearCoat.w;
#endif
#ifdef SHEEN
info.sheen*=info.clearCoat.w;
#endif
#endif
#endif
#else
#ifdef SPOTLIGHT0
#ifdef IESLIGHTTEXTURE0
info=computeIESSpotLighting(viewDirectionW,normalW,vLightData0,vLightDirection0,diffuse0.rgb,vLightSpecular0.rgb,diffuse0.a,glossiness,iesLightTexture0);
#else
info=computeSpotLighting(viewDirectionW,normalW,vLightData0,vLightDirection0,diffuse0.rgb,vLightSpecular0.rgb,diffuse0.a,glossiness);
#endif
#elif defined(HEMILIGHT0)
info=computeHemisphericLighting(viewDirectionW,normalW,vLightData0,diffuse0.rgb,vLightSpecular0.rgb,vLightGround0,glossiness);
#elif defined(POINTLIGHT0) || defined(DIRLIGHT0)
info=computeLighting(viewDirectionW,normalW,vLightData0,diffuse0.rgb,vLightSpecular0.rgb,diffuse0.a,glossiness);
#elif defined(AREALIGHT0) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE0)
info=computeAreaLightingWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture0,viewDirectionW,normalW,vPositionW,vLightData0.xyz,vLightWidth0.rgb,vLightHeight0.rgb,diffuse0.rgb,vLightSpecular0.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#else
info=computeAreaLighting(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData0.xyz,vLightWidth0.rgb,vLightHeight0.rgb,diffuse0.rgb,vLightSpecular0.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#endif
);
#elif defined(CLUSTLIGHT0) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData0,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(lightDataTexture0,tileMaskTexture0,viewDirectionW,normalW,vLightData0,ivec2(vSliceRanges0[sliceIndex]),glossiness);}
#endif
#endif
#ifdef PROJECTEDLIGHTTEXTURE0
info.diffuse*=computeProjectionTextureDiffuseLighting(projectionLightTexture0,textureProjectionMatrix0,vPositionW);
#endif
#endif
#ifdef SHADOW0
#ifdef SHADOWCSM0
for (int i=0; i<SHADOWCSMNUM_CASCADES0; i++)
{
#ifdef SHADOWCSM_RIGHTHANDED0
diff0=viewFrustumZ0[i]+vPositionFromCamera0.z;
#else
diff0=viewFrustumZ0[i]-vPositionFromCamera0.z;
#endif
if (diff0>=0.) {index0=i;break;}}
#ifdef SHADOWCSMUSESHADOWMAXZ0
if (index0>=0)
#endif
{
#if defined(SHADOWPCF0)
#if defined(SHADOWLOWQUALITY0)
shadow=computeShadowWithCSMPCF1(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.x,shadowsInfo0.w);
#elif defined(SHADOWMEDIUMQUALITY0)
shadow=computeShadowWithCSMPCF3(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.yz,shadowsInfo0.x,shadowsInfo0.w);
#else
shadow=computeShadowWithCSMPCF5(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.yz,shadowsInfo0.x,shadowsInfo0.w);
#endif
#elif defined(SHADOWPCSS0)
#if defined(SHADOWLOWQUALITY0)
shadow=computeShadowWithCSMPCSS16(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w,lightSizeUVCorrection0[index0],depthCorrection0[index0],penumbraDarkness0);
#elif defined(SHADOWMEDIUMQUALITY0)
shadow=computeShadowWithCSMPCSS32(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w,lightSizeUVCorrection0[index0],depthCorrection0[index0],penumbraDarkness0);
#else
shadow=computeShadowWithCSMPCSS64(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w,lightSizeUVCorrection0[index0],depthCorrection0[index0],penumbraDarkness0);
#endif
#else
shadow=computeShadowCSM(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.x,shadowsInfo0.w);
#endif
#ifdef SHADOWCSMDEBUG0
shadowDebug0=vec3(shadow)*vCascadeColorsMultiplier0[index0];
#endif
#ifndef SHADOWCSMNOBLEND0
float frustumLength=frustumLengths0[index0];float diffRatio=clamp(diff0/frustumLength,0.,1.)*cascadeBlendFactor0;if (index0<(SHADOWCSMNUM_CASCADES0-1) && diffRatio<1.)
{index0+=1;float nextShadow=0.;
#if defined(SHADOWPCF0)
#if defined(SHADOWLOWQUALITY0)
nextShadow=computeShadowWithCSMPCF1(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.x,shadowsInfo0.w);
#elif defined(SHADOWMEDIUMQUALITY0)
nextShadow=computeShadowWithCSMPCF3(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.yz,shadowsInfo0.x,shadowsInfo0.w);
#else
nextShadow=computeShadowWithCSMPCF5(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.yz,shadowsInfo0.x,shadowsInfo0.w);
#endif
#elif defined(SHADOWPCSS0)
#if defined(SHADOWLOWQUALITY0)
nextShadow=computeShadowWithCSMPCSS16(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w,lightSizeUVCorrection0[index0],depthCorrection0[index0],penumbraDarkness0);
#elif defined(SHADOWMEDIUMQUALITY0)
nextShadow=computeShadowWithCSMPCSS32(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w,lightSizeUVCorrection0[index0],depthCorrection0[index0],penumbraDarkness0);
#else
nextShadow=computeShadowWithCSMPCSS64(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w,lightSizeUVCorrection0[index0],depthCorrection0[index0],penumbraDarkness0);
#endif
#else
nextShadow=computeShadowCSM(float(index0),vPositionFromLight0[index0],vDepthMetric0[index0],shadowTexture0,shadowsInfo0.x,shadowsInfo0.w);
#endif
shadow=mix(nextShadow,shadow,diffRatio);
#ifdef SHADOWCSMDEBUG0
shadowDebug0=mix(vec3(nextShadow)*vCascadeColorsMultiplier0[index0],shadowDebug0,diffRatio);
#endif
}
#endif
}
#elif defined(SHADOWCLOSEESM0)
#if defined(SHADOWCUBE0)
shadow=computeShadowWithCloseESMCube(vPositionW,vLightData0.xyz,shadowTexture0,shadowsInfo0.x,shadowsInfo0.z,depthValues0);
#else
shadow=computeShadowWithCloseESM(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.x,shadowsInfo0.z,shadowsInfo0.w);
#endif
#elif defined(SHADOWESM0)
#if defined(SHADOWCUBE0)
shadow=computeShadowWithESMCube(vPositionW,vLightData0.xyz,shadowTexture0,shadowsInfo0.x,shadowsInfo0.z,depthValues0);
#else
shadow=computeShadowWithESM(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.x,shadowsInfo0.z,shadowsInfo0.w);
#endif
#elif defined(SHADOWPOISSON0)
#if defined(SHADOWCUBE0)
shadow=computeShadowWithPoissonSamplingCube(vPositionW,vLightData0.xyz,shadowTexture0,shadowsInfo0.y,shadowsInfo0.x,depthValues0);
#else
shadow=computeShadowWithPoissonSampling(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.x,shadowsInfo0.w);
#endif
#elif defined(SHADOWPCF0)
#if defined(SHADOWLOWQUALITY0)
shadow=computeShadowWithPCF1(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.x,shadowsInfo0.w);
#elif defined(SHADOWMEDIUMQUALITY0)
shadow=computeShadowWithPCF3(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.yz,shadowsInfo0.x,shadowsInfo0.w);
#else
shadow=computeShadowWithPCF5(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.yz,shadowsInfo0.x,shadowsInfo0.w);
#endif
#elif defined(SHADOWPCSS0)
#if defined(SHADOWLOWQUALITY0)
shadow=computeShadowWithPCSS16(vPositionFromLight0,vDepthMetric0,depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w);
#elif defined(SHADOWMEDIUMQUALITY0)
shadow=computeShadowWithPCSS32(vPositionFromLight0,vDepthMetric0,depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w);
#else
shadow=computeShadowWithPCSS64(vPositionFromLight0,vDepthMetric0,depthTexture0,shadowTexture0,shadowsInfo0.y,shadowsInfo0.z,shadowsInfo0.x,shadowsInfo0.w);
#endif
#else
#if defined(SHADOWCUBE0)
shadow=computeShadowCube(vPositionW,vLightData0.xyz,shadowTexture0,shadowsInfo0.x,depthValues0);
#else
shadow=computeShadow(vPositionFromLight0,vDepthMetric0,shadowTexture0,shadowsInfo0.x,shadowsInfo0.w);
#endif
#endif
#ifdef SHADOWONLY
#ifndef SHADOWINUSE
#define SHADOWINUSE
#endif
globalShadow+=shadow;shadowLightCount+=1.0;
#endif
#else
shadow=1.;
#endif
aggShadow+=shadow;numLights+=1.0;
#ifndef SHADOWONLY
#ifdef CUSTOMUSERLIGHTING
diffuseBase+=computeCustomDiffuseLighting(info,diffuseBase,shadow);
#ifdef SPECULARTERM
specularBase+=computeCustomSpecularLighting(info,specularBase,shadow);
#endif
#elif defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED0)
diffuseBase+=lightmapColor.rgb*shadow;
#ifdef SPECULARTERM
#ifndef LIGHTMAPNOSPECULAR0
specularBase+=info.specular*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef CLEARCOAT
#ifndef LIGHTMAPNOSPECULAR0
clearCoatBase+=info.clearCoat.rgb*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef SHEEN
#ifndef LIGHTMAPNOSPECULAR0
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#else
#ifdef SHADOWCSMDEBUG0
diffuseBase+=info.diffuse*shadowDebug0;
#else
diffuseBase+=info.diffuse*shadow;
#endif
#ifdef SS_TRANSLUCENCY
diffuseTransmissionBase+=info.diffuseTransmission*shadow;
#endif
#ifdef SPECULARTERM
specularBase+=info.specular*shadow;
#endif
#ifdef CLEARCOAT
clearCoatBase+=info.clearCoat.rgb*shadow;
#endif
#ifdef SHEEN
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#endif
#endif

#ifdef LIGHT1
#if defined(SHADOWONLY) || defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED1) && defined(LIGHTMAPNOSPECULAR1)
#else
vec4 diffuse1=vLightDiffuse1;
#define CUSTOM_LIGHT1_COLOR 
#if defined(PBR) && defined(CLUSTLIGHT1) && defined(CLUSTLIGHT_BATCH) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData1,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(
lightDataTexture1,
tileMaskTexture1,
vLightData1,
ivec2(vSliceRanges1[sliceIndex]),
viewDirectionW,
normalW,
vPositionW,
surfaceAlbedo,
reflectivityOut
#ifdef IRIDESCENCE
,iridescenceIntensity
#endif
#ifdef SS_TRANSLUCENCY
,subSurfaceOut
#endif
#ifdef SPECULARTERM
,AARoughnessFactors.x
#endif
#ifdef ANISOTROPIC
,anisotropicOut
#endif
#ifdef SHEEN
,sheenOut
#endif
#ifdef CLEARCOAT
,clearcoatOut
#endif
);}
#elif defined(PBR)
#ifdef SPOTLIGHT1
preInfo=computePointAndSpotPreLightingInfo(vLightData1,viewDirectionW,normalW,vPositionW);
#elif defined(POINTLIGHT1)
preInfo=computePointAndSpotPreLightingInfo(vLightData1,viewDirectionW,normalW,vPositionW);
#elif defined(HEMILIGHT1)
preInfo=computeHemisphericPreLightingInfo(vLightData1,viewDirectionW,normalW);
#elif defined(DIRLIGHT1)
preInfo=computeDirectionalPreLightingInfo(vLightData1,viewDirectionW,normalW);
#elif defined(AREALIGHT1) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE1)
preInfo=computeAreaPreLightingInfoWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture1,viewDirectionW,normalW,vPositionW,vLightData1,vLightWidth1.xyz,vLightHeight1.xyz,roughness);
#else
preInfo=computeAreaPreLightingInfo(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData1,vLightWidth1.xyz,vLightHeight1.xyz,roughness);
#endif
#endif
preInfo.NdotV=NdotV;
#ifdef SPOTLIGHT1
#ifdef LIGHT_FALLOFF_GLTF1
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff1.y);
#ifdef IESLIGHTTEXTURE1
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection1.xyz,preInfo.L,iesLightTexture1);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_GLTF(vLightDirection1.xyz,preInfo.L,vLightFalloff1.z,vLightFalloff1.w);
#endif
#elif defined(LIGHT_FALLOFF_PHYSICAL1)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#ifdef IESLIGHTTEXTURE1
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection1.xyz,preInfo.L,iesLightTexture1);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Physical(vLightDirection1.xyz,preInfo.L,vLightDirection1.w);
#endif
#elif defined(LIGHT_FALLOFF_STANDARD1)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff1.x);
#ifdef IESLIGHTTEXTURE1
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection1.xyz,preInfo.L,iesLightTexture1);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Standard(vLightDirection1.xyz,preInfo.L,vLightDirection1.w,vLightData1.w);
#endif
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff1.x,vLightFalloff1.y);
#ifdef IESLIGHTTEXTURE1
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection1.xyz,preInfo.L,iesLightTexture1);
#else
preInfo.attenuation*=computeDirectionalLightFalloff(vLightDirection1.xyz,preInfo.L,vLightDirection1.w,vLightData1.w,vLightFalloff1.z,vLightFalloff1.w);
#endif
#endif
#elif defined(POINTLIGHT1)
#ifdef LIGHT_FALLOFF_GLTF1
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff1.y);
#elif defined(LIGHT_FALLOFF_PHYSICAL1)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#elif defined(LIGHT_FALLOFF_STANDARD1)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff1.x);
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff1.x,vLightFalloff1.y);
#endif
#else
preInfo.attenuation=1.0;
#endif
#if defined(HEMILIGHT1)
preInfo.roughness=roughness;
#elif defined(AREALIGHT1) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
preInfo.roughness=roughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(roughness,vLightSpecular1.a,preInfo.lightDistance);
#endif
preInfo.diffuseRoughness=diffuseRoughness;preInfo.surfaceAlbedo=surfaceAlbedo;
#ifdef IRIDESCENCE
preInfo.iridescenceIntensity=iridescenceIntensity;
#endif
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission=vec3(0.0);
#endif
#ifdef HEMILIGHT1
info.diffuse=computeHemisphericDiffuseLighting(preInfo,diffuse1.rgb,vLightGround1);
#elif defined(AREALIGHT1) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.diffuse=computeAreaDiffuseLighting(preInfo,diffuse1.rgb);
#elif defined(SS_TRANSLUCENCY)
#ifndef SS_TRANSLUCENCY_LEGACY
info.diffuse=computeDiffuseLighting(preInfo,diffuse1.rgb)*(1.0-subSurfaceOut.translucencyIntensity);info.diffuseTransmission=computeDiffuseTransmittedLighting(preInfo,diffuse1.rgb,subSurfaceOut.transmittance); 
#else
info.diffuse=computeDiffuseTransmittedLighting(preInfo,diffuse1.rgb,subSurfaceOut.transmittance);
#endif
#else
info.diffuse=computeDiffuseLighting(preInfo,diffuse1.rgb);
#endif
#ifdef SPECULARTERM
#if defined(AREALIGHT1) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.specular=computeAreaSpecularLighting(preInfo,vLightSpecular1.rgb,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#else
#if (CONDUCTOR_SPECULAR_MODEL==CONDUCTOR_SPECULAR_MODEL_OPENPBR)
{vec3 metalFresnel=reflectivityOut.specularWeight*getF82Specular(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90,reflectivityOut.roughness);vec3 dielectricFresnel=fresnelSchlickGGX(preInfo.VdotH,reflectivityOut.dielectricColorF0,reflectivityOut.colorReflectanceF90);coloredFresnel=mix(dielectricFresnel,metalFresnel,reflectivityOut.metallic);}
#else
coloredFresnel=fresnelSchlickGGX(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#endif
#ifndef LEGACY_SPECULAR_ENERGY_CONSERVATION
{float NdotH=dot(normalW,preInfo.H);vec3 fresnel=fresnelSchlickGGX(NdotH,vec3(reflectanceF0),specularEnvironmentR90);info.diffuse*=(vec3(1.0)-fresnel);}
#endif
#ifdef ANISOTROPIC
info.specular=computeAnisotropicSpecularLighting(preInfo,viewDirectionW,normalW,anisotropicOut.anisotropicTangent,anisotropicOut.anisotropicBitangent,anisotropicOut.anisotropy,clearcoatOut.specularEnvironmentR0,specularEnvironmentR90,AARoughnessFactors.x,diffuse1.rgb);
#else
info.specular=computeSpecularLighting(preInfo,normalW,clearcoatOut.specularEnvironmentR0,coloredFresnel,AARoughnessFactors.x,diffuse1.rgb);
#endif
#endif
#endif
#ifndef AREALIGHT1
#ifdef SHEEN
#ifdef SHEEN_LINKWITHALBEDO
preInfo.roughness=sheenOut.sheenIntensity;
#else
#ifdef HEMILIGHT1
preInfo.roughness=sheenOut.sheenRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(sheenOut.sheenRoughness,vLightSpecular1.a,preInfo.lightDistance);
#endif
#endif
info.sheen=computeSheenLighting(preInfo,normalW,sheenOut.sheenColor,specularEnvironmentR90,AARoughnessFactors.x,diffuse1.rgb);
#endif
#ifdef CLEARCOAT
#ifdef HEMILIGHT1
preInfo.roughness=clearcoatOut.clearCoatRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(clearcoatOut.clearCoatRoughness,vLightSpecular1.a,preInfo.lightDistance);
#endif
info.clearCoat=computeClearCoatLighting(preInfo,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatAARoughnessFactors.x,clearcoatOut.clearCoatIntensity,diffuse1.rgb);
#ifdef CLEARCOAT_TINT
absorption=computeClearCoatLightingAbsorption(clearcoatOut.clearCoatNdotVRefract,preInfo.L,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatColor,clearcoatOut.clearCoatThickness,clearcoatOut.clearCoatIntensity);info.diffuse*=absorption;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=absorption;
#endif
#ifdef SPECULARTERM
info.specular*=absorption;
#endif
#endif
info.diffuse*=info.clearCoat.w;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=info.clearCoat.w;
#endif
#ifdef SPECULARTERM
info.specular*=info.clearCoat.w;
#endif
#ifdef SHEEN
info.sheen*=info.clearCoat.w;
#endif
#endif
#endif
#else
#ifdef SPOTLIGHT1
#ifdef IESLIGHTTEXTURE1
info=computeIESSpotLighting(viewDirectionW,normalW,vLightData1,vLightDirection1,diffuse1.rgb,vLightSpecular1.rgb,diffuse1.a,glossiness,iesLightTexture1);
#else
info=computeSpotLighting(viewDirectionW,normalW,vLightData1,vLightDirection1,diffuse1.rgb,vLightSpecular1.rgb,diffuse1.a,glossiness);
#endif
#elif defined(HEMILIGHT1)
info=computeHemisphericLighting(viewDirectionW,normalW,vLightData1,diffuse1.rgb,vLightSpecular1.rgb,vLightGround1,glossiness);
#elif defined(POINTLIGHT1) || defined(DIRLIGHT1)
info=computeLighting(viewDirectionW,normalW,vLightData1,diffuse1.rgb,vLightSpecular1.rgb,diffuse1.a,glossiness);
#elif defined(AREALIGHT1) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE1)
info=computeAreaLightingWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture1,viewDirectionW,normalW,vPositionW,vLightData1.xyz,vLightWidth1.rgb,vLightHeight1.rgb,diffuse1.rgb,vLightSpecular1.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#else
info=computeAreaLighting(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData1.xyz,vLightWidth1.rgb,vLightHeight1.rgb,diffuse1.rgb,vLightSpecular1.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#endif
);
#elif defined(CLUSTLIGHT1) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData1,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(lightDataTexture1,tileMaskTexture1,viewDirectionW,normalW,vLightData1,ivec2(vSliceRanges1[sliceIndex]),glossiness);}
#endif
#endif
#ifdef PROJECTEDLIGHTTEXTURE1
info.diffuse*=computeProjectionTextureDiffuseLighting(projectionLightTexture1,textureProjectionMatrix1,vPositionW);
#endif
#endif
#ifdef SHADOW1
#ifdef SHADOWCSM1
for (int i=0; i<SHADOWCSMNUM_CASCADES1; i++)
{
#ifdef SHADOWCSM_RIGHTHANDED1
diff1=viewFrustumZ1[i]+vPositionFromCamera1.z;
#else
diff1=viewFrustumZ1[i]-vPositionFromCamera1.z;
#endif
if (diff1>=0.) {index1=i;break;}}
#ifdef SHADOWCSMUSESHADOWMAXZ1
if (index1>=0)
#endif
{
#if defined(SHADOWPCF1)
#if defined(SHADOWLOWQUALITY1)
shadow=computeShadowWithCSMPCF1(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.x,shadowsInfo1.w);
#elif defined(SHADOWMEDIUMQUALITY1)
shadow=computeShadowWithCSMPCF3(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.yz,shadowsInfo1.x,shadowsInfo1.w);
#else
shadow=computeShadowWithCSMPCF5(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.yz,shadowsInfo1.x,shadowsInfo1.w);
#endif
#elif defined(SHADOWPCSS1)
#if defined(SHADOWLOWQUALITY1)
shadow=computeShadowWithCSMPCSS16(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w,lightSizeUVCorrection1[index1],depthCorrection1[index1],penumbraDarkness1);
#elif defined(SHADOWMEDIUMQUALITY1)
shadow=computeShadowWithCSMPCSS32(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w,lightSizeUVCorrection1[index1],depthCorrection1[index1],penumbraDarkness1);
#else
shadow=computeShadowWithCSMPCSS64(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w,lightSizeUVCorrection1[index1],depthCorrection1[index1],penumbraDarkness1);
#endif
#else
shadow=computeShadowCSM(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.x,shadowsInfo1.w);
#endif
#ifdef SHADOWCSMDEBUG1
shadowDebug1=vec3(shadow)*vCascadeColorsMultiplier1[index1];
#endif
#ifndef SHADOWCSMNOBLEND1
float frustumLength=frustumLengths1[index1];float diffRatio=clamp(diff1/frustumLength,0.,1.)*cascadeBlendFactor1;if (index1<(SHADOWCSMNUM_CASCADES1-1) && diffRatio<1.)
{index1+=1;float nextShadow=0.;
#if defined(SHADOWPCF1)
#if defined(SHADOWLOWQUALITY1)
nextShadow=computeShadowWithCSMPCF1(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.x,shadowsInfo1.w);
#elif defined(SHADOWMEDIUMQUALITY1)
nextShadow=computeShadowWithCSMPCF3(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.yz,shadowsInfo1.x,shadowsInfo1.w);
#else
nextShadow=computeShadowWithCSMPCF5(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.yz,shadowsInfo1.x,shadowsInfo1.w);
#endif
#elif defined(SHADOWPCSS1)
#if defined(SHADOWLOWQUALITY1)
nextShadow=computeShadowWithCSMPCSS16(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w,lightSizeUVCorrection1[index1],depthCorrection1[index1],penumbraDarkness1);
#elif defined(SHADOWMEDIUMQUALITY1)
nextShadow=computeShadowWithCSMPCSS32(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w,lightSizeUVCorrection1[index1],depthCorrection1[index1],penumbraDarkness1);
#else
nextShadow=computeShadowWithCSMPCSS64(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w,lightSizeUVCorrection1[index1],depthCorrection1[index1],penumbraDarkness1);
#endif
#else
nextShadow=computeShadowCSM(float(index1),vPositionFromLight1[index1],vDepthMetric1[index1],shadowTexture1,shadowsInfo1.x,shadowsInfo1.w);
#endif
shadow=mix(nextShadow,shadow,diffRatio);
#ifdef SHADOWCSMDEBUG1
shadowDebug1=mix(vec3(nextShadow)*vCascadeColorsMultiplier1[index1],shadowDebug1,diffRatio);
#endif
}
#endif
}
#elif defined(SHADOWCLOSEESM1)
#if defined(SHADOWCUBE1)
shadow=computeShadowWithCloseESMCube(vPositionW,vLightData1.xyz,shadowTexture1,shadowsInfo1.x,shadowsInfo1.z,depthValues1);
#else
shadow=computeShadowWithCloseESM(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.x,shadowsInfo1.z,shadowsInfo1.w);
#endif
#elif defined(SHADOWESM1)
#if defined(SHADOWCUBE1)
shadow=computeShadowWithESMCube(vPositionW,vLightData1.xyz,shadowTexture1,shadowsInfo1.x,shadowsInfo1.z,depthValues1);
#else
shadow=computeShadowWithESM(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.x,shadowsInfo1.z,shadowsInfo1.w);
#endif
#elif defined(SHADOWPOISSON1)
#if defined(SHADOWCUBE1)
shadow=computeShadowWithPoissonSamplingCube(vPositionW,vLightData1.xyz,shadowTexture1,shadowsInfo1.y,shadowsInfo1.x,depthValues1);
#else
shadow=computeShadowWithPoissonSampling(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.x,shadowsInfo1.w);
#endif
#elif defined(SHADOWPCF1)
#if defined(SHADOWLOWQUALITY1)
shadow=computeShadowWithPCF1(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.x,shadowsInfo1.w);
#elif defined(SHADOWMEDIUMQUALITY1)
shadow=computeShadowWithPCF3(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.yz,shadowsInfo1.x,shadowsInfo1.w);
#else
shadow=computeShadowWithPCF5(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.yz,shadowsInfo1.x,shadowsInfo1.w);
#endif
#elif defined(SHADOWPCSS1)
#if defined(SHADOWLOWQUALITY1)
shadow=computeShadowWithPCSS16(vPositionFromLight1,vDepthMetric1,depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w);
#elif defined(SHADOWMEDIUMQUALITY1)
shadow=computeShadowWithPCSS32(vPositionFromLight1,vDepthMetric1,depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w);
#else
shadow=computeShadowWithPCSS64(vPositionFromLight1,vDepthMetric1,depthTexture1,shadowTexture1,shadowsInfo1.y,shadowsInfo1.z,shadowsInfo1.x,shadowsInfo1.w);
#endif
#else
#if defined(SHADOWCUBE1)
shadow=computeShadowCube(vPositionW,vLightData1.xyz,shadowTexture1,shadowsInfo1.x,depthValues1);
#else
shadow=computeShadow(vPositionFromLight1,vDepthMetric1,shadowTexture1,shadowsInfo1.x,shadowsInfo1.w);
#endif
#endif
#ifdef SHADOWONLY
#ifndef SHADOWINUSE
#define SHADOWINUSE
#endif
globalShadow+=shadow;shadowLightCount+=1.0;
#endif
#else
shadow=1.;
#endif
aggShadow+=shadow;numLights+=1.0;
#ifndef SHADOWONLY
#ifdef CUSTOMUSERLIGHTING
diffuseBase+=computeCustomDiffuseLighting(info,diffuseBase,shadow);
#ifdef SPECULARTERM
specularBase+=computeCustomSpecularLighting(info,specularBase,shadow);
#endif
#elif defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED1)
diffuseBase+=lightmapColor.rgb*shadow;
#ifdef SPECULARTERM
#ifndef LIGHTMAPNOSPECULAR1
specularBase+=info.specular*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef CLEARCOAT
#ifndef LIGHTMAPNOSPECULAR1
clearCoatBase+=info.clearCoat.rgb*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef SHEEN
#ifndef LIGHTMAPNOSPECULAR1
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#else
#ifdef SHADOWCSMDEBUG1
diffuseBase+=info.diffuse*shadowDebug1;
#else
diffuseBase+=info.diffuse*shadow;
#endif
#ifdef SS_TRANSLUCENCY
diffuseTransmissionBase+=info.diffuseTransmission*shadow;
#endif
#ifdef SPECULARTERM
specularBase+=info.specular*shadow;
#endif
#ifdef CLEARCOAT
clearCoatBase+=info.clearCoat.rgb*shadow;
#endif
#ifdef SHEEN
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#endif
#endif

#ifdef LIGHT2
#if defined(SHADOWONLY) || defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED2) && defined(LIGHTMAPNOSPECULAR2)
#else
vec4 diffuse2=vLightDiffuse2;
#define CUSTOM_LIGHT2_COLOR 
#if defined(PBR) && defined(CLUSTLIGHT2) && defined(CLUSTLIGHT_BATCH) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData2,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(
lightDataTexture2,
tileMaskTexture2,
vLightData2,
ivec2(vSliceRanges2[sliceIndex]),
viewDirectionW,
normalW,
vPositionW,
surfaceAlbedo,
reflectivityOut
#ifdef IRIDESCENCE
,iridescenceIntensity
#endif
#ifdef SS_TRANSLUCENCY
,subSurfaceOut
#endif
#ifdef SPECULARTERM
,AARoughnessFactors.x
#endif
#ifdef ANISOTROPIC
,anisotropicOut
#endif
#ifdef SHEEN
,sheenOut
#endif
#ifdef CLEARCOAT
,clearcoatOut
#endif
);}
#elif defined(PBR)
#ifdef SPOTLIGHT2
preInfo=computePointAndSpotPreLightingInfo(vLightData2,viewDirectionW,normalW,vPositionW);
#elif defined(POINTLIGHT2)
preInfo=computePointAndSpotPreLightingInfo(vLightData2,viewDirectionW,normalW,vPositionW);
#elif defined(HEMILIGHT2)
preInfo=computeHemisphericPreLightingInfo(vLightData2,viewDirectionW,normalW);
#elif defined(DIRLIGHT2)
preInfo=computeDirectionalPreLightingInfo(vLightData2,viewDirectionW,normalW);
#elif defined(AREALIGHT2) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE2)
preInfo=computeAreaPreLightingInfoWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture2,viewDirectionW,normalW,vPositionW,vLightData2,vLightWidth2.xyz,vLightHeight2.xyz,roughness);
#else
preInfo=computeAreaPreLightingInfo(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData2,vLightWidth2.xyz,vLightHeight2.xyz,roughness);
#endif
#endif
preInfo.NdotV=NdotV;
#ifdef SPOTLIGHT2
#ifdef LIGHT_FALLOFF_GLTF2
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff2.y);
#ifdef IESLIGHTTEXTURE2
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection2.xyz,preInfo.L,iesLightTexture2);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_GLTF(vLightDirection2.xyz,preInfo.L,vLightFalloff2.z,vLightFalloff2.w);
#endif
#elif defined(LIGHT_FALLOFF_PHYSICAL2)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#ifdef IESLIGHTTEXTURE2
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection2.xyz,preInfo.L,iesLightTexture2);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Physical(vLightDirection2.xyz,preInfo.L,vLightDirection2.w);
#endif
#elif defined(LIGHT_FALLOFF_STANDARD2)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff2.x);
#ifdef IESLIGHTTEXTURE2
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection2.xyz,preInfo.L,iesLightTexture2);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Standard(vLightDirection2.xyz,preInfo.L,vLightDirection2.w,vLightData2.w);
#endif
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff2.x,vLightFalloff2.y);
#ifdef IESLIGHTTEXTURE2
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection2.xyz,preInfo.L,iesLightTexture2);
#else
preInfo.attenuation*=computeDirectionalLightFalloff(vLightDirection2.xyz,preInfo.L,vLightDirection2.w,vLightData2.w,vLightFalloff2.z,vLightFalloff2.w);
#endif
#endif
#elif defined(POINTLIGHT2)
#ifdef LIGHT_FALLOFF_GLTF2
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff2.y);
#elif defined(LIGHT_FALLOFF_PHYSICAL2)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#elif defined(LIGHT_FALLOFF_STANDARD2)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff2.x);
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff2.x,vLightFalloff2.y);
#endif
#else
preInfo.attenuation=1.0;
#endif
#if defined(HEMILIGHT2)
preInfo.roughness=roughness;
#elif defined(AREALIGHT2) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
preInfo.roughness=roughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(roughness,vLightSpecular2.a,preInfo.lightDistance);
#endif
preInfo.diffuseRoughness=diffuseRoughness;preInfo.surfaceAlbedo=surfaceAlbedo;
#ifdef IRIDESCENCE
preInfo.iridescenceIntensity=iridescenceIntensity;
#endif
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission=vec3(0.0);
#endif
#ifdef HEMILIGHT2
info.diffuse=computeHemisphericDiffuseLighting(preInfo,diffuse2.rgb,vLightGround2);
#elif defined(AREALIGHT2) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.diffuse=computeAreaDiffuseLighting(preInfo,diffuse2.rgb);
#elif defined(SS_TRANSLUCENCY)
#ifndef SS_TRANSLUCENCY_LEGACY
info.diffuse=computeDiffuseLighting(preInfo,diffuse2.rgb)*(1.0-subSurfaceOut.translucencyIntensity);info.diffuseTransmission=computeDiffuseTransmittedLighting(preInfo,diffuse2.rgb,subSurfaceOut.transmittance); 
#else
info.diffuse=computeDiffuseTransmittedLighting(preInfo,diffuse2.rgb,subSurfaceOut.transmittance);
#endif
#else
info.diffuse=computeDiffuseLighting(preInfo,diffuse2.rgb);
#endif
#ifdef SPECULARTERM
#if defined(AREALIGHT2) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.specular=computeAreaSpecularLighting(preInfo,vLightSpecular2.rgb,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#else
#if (CONDUCTOR_SPECULAR_MODEL==CONDUCTOR_SPECULAR_MODEL_OPENPBR)
{vec3 metalFresnel=reflectivityOut.specularWeight*getF82Specular(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90,reflectivityOut.roughness);vec3 dielectricFresnel=fresnelSchlickGGX(preInfo.VdotH,reflectivityOut.dielectricColorF0,reflectivityOut.colorReflectanceF90);coloredFresnel=mix(dielectricFresnel,metalFresnel,reflectivityOut.metallic);}
#else
coloredFresnel=fresnelSchlickGGX(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#endif
#ifndef LEGACY_SPECULAR_ENERGY_CONSERVATION
{float NdotH=dot(normalW,preInfo.H);vec3 fresnel=fresnelSchlickGGX(NdotH,vec3(reflectanceF0),specularEnvironmentR90);info.diffuse*=(vec3(1.0)-fresnel);}
#endif
#ifdef ANISOTROPIC
info.specular=computeAnisotropicSpecularLighting(preInfo,viewDirectionW,normalW,anisotropicOut.anisotropicTangent,anisotropicOut.anisotropicBitangent,anisotropicOut.anisotropy,clearcoatOut.specularEnvironmentR0,specularEnvironmentR90,AARoughnessFactors.x,diffuse2.rgb);
#else
info.specular=computeSpecularLighting(preInfo,normalW,clearcoatOut.specularEnvironmentR0,coloredFresnel,AARoughnessFactors.x,diffuse2.rgb);
#endif
#endif
#endif
#ifndef AREALIGHT2
#ifdef SHEEN
#ifdef SHEEN_LINKWITHALBEDO
preInfo.roughness=sheenOut.sheenIntensity;
#else
#ifdef HEMILIGHT2
preInfo.roughness=sheenOut.sheenRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(sheenOut.sheenRoughness,vLightSpecular2.a,preInfo.lightDistance);
#endif
#endif
info.sheen=computeSheenLighting(preInfo,normalW,sheenOut.sheenColor,specularEnvironmentR90,AARoughnessFactors.x,diffuse2.rgb);
#endif
#ifdef CLEARCOAT
#ifdef HEMILIGHT2
preInfo.roughness=clearcoatOut.clearCoatRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(clearcoatOut.clearCoatRoughness,vLightSpecular2.a,preInfo.lightDistance);
#endif
info.clearCoat=computeClearCoatLighting(preInfo,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatAARoughnessFactors.x,clearcoatOut.clearCoatIntensity,diffuse2.rgb);
#ifdef CLEARCOAT_TINT
absorption=computeClearCoatLightingAbsorption(clearcoatOut.clearCoatNdotVRefract,preInfo.L,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatColor,clearcoatOut.clearCoatThickness,clearcoatOut.clearCoatIntensity);info.diffuse*=absorption;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=absorption;
#endif
#ifdef SPECULARTERM
info.specular*=absorption;
#endif
#endif
info.diffuse*=info.clearCoat.w;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=info.clearCoat.w;
#endif
#ifdef SPECULARTERM
info.specular*=info.clearCoat.w;
#endif
#ifdef SHEEN
info.sheen*=info.clearCoat.w;
#endif
#endif
#endif
#else
#ifdef SPOTLIGHT2
#ifdef IESLIGHTTEXTURE2
info=computeIESSpotLighting(viewDirectionW,normalW,vLightData2,vLightDirection2,diffuse2.rgb,vLightSpecular2.rgb,diffuse2.a,glossiness,iesLightTexture2);
#else
info=computeSpotLighting(viewDirectionW,normalW,vLightData2,vLightDirection2,diffuse2.rgb,vLightSpecular2.rgb,diffuse2.a,glossiness);
#endif
#elif defined(HEMILIGHT2)
info=computeHemisphericLighting(viewDirectionW,normalW,vLightData2,diffuse2.rgb,vLightSpecular2.rgb,vLightGround2,glossiness);
#elif defined(POINTLIGHT2) || defined(DIRLIGHT2)
info=computeLighting(viewDirectionW,normalW,vLightData2,diffuse2.rgb,vLightSpecular2.rgb,diffuse2.a,glossiness);
#elif defined(AREALIGHT2) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE2)
info=computeAreaLightingWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture2,viewDirectionW,normalW,vPositionW,vLightData2.xyz,vLightWidth2.rgb,vLightHeight2.rgb,diffuse2.rgb,vLightSpecular2.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#else
info=computeAreaLighting(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData2.xyz,vLightWidth2.rgb,vLightHeight2.rgb,diffuse2.rgb,vLightSpecular2.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#endif
);
#elif defined(CLUSTLIGHT2) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData2,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(lightDataTexture2,tileMaskTexture2,viewDirectionW,normalW,vLightData2,ivec2(vSliceRanges2[sliceIndex]),glossiness);}
#endif
#endif
#ifdef PROJECTEDLIGHTTEXTURE2
info.diffuse*=computeProjectionTextureDiffuseLighting(projectionLightTexture2,textureProjectionMatrix2,vPositionW);
#endif
#endif
#ifdef SHADOW2
#ifdef SHADOWCSM2
for (int i=0; i<SHADOWCSMNUM_CASCADES2; i++)
{
#ifdef SHADOWCSM_RIGHTHANDED2
diff2=viewFrustumZ2[i]+vPositionFromCamera2.z;
#else
diff2=viewFrustumZ2[i]-vPositionFromCamera2.z;
#endif
if (diff2>=0.) {index2=i;break;}}
#ifdef SHADOWCSMUSESHADOWMAXZ2
if (index2>=0)
#endif
{
#if defined(SHADOWPCF2)
#if defined(SHADOWLOWQUALITY2)
shadow=computeShadowWithCSMPCF1(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.x,shadowsInfo2.w);
#elif defined(SHADOWMEDIUMQUALITY2)
shadow=computeShadowWithCSMPCF3(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.yz,shadowsInfo2.x,shadowsInfo2.w);
#else
shadow=computeShadowWithCSMPCF5(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.yz,shadowsInfo2.x,shadowsInfo2.w);
#endif
#elif defined(SHADOWPCSS2)
#if defined(SHADOWLOWQUALITY2)
shadow=computeShadowWithCSMPCSS16(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w,lightSizeUVCorrection2[index2],depthCorrection2[index2],penumbraDarkness2);
#elif defined(SHADOWMEDIUMQUALITY2)
shadow=computeShadowWithCSMPCSS32(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w,lightSizeUVCorrection2[index2],depthCorrection2[index2],penumbraDarkness2);
#else
shadow=computeShadowWithCSMPCSS64(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w,lightSizeUVCorrection2[index2],depthCorrection2[index2],penumbraDarkness2);
#endif
#else
shadow=computeShadowCSM(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.x,shadowsInfo2.w);
#endif
#ifdef SHADOWCSMDEBUG2
shadowDebug2=vec3(shadow)*vCascadeColorsMultiplier2[index2];
#endif
#ifndef SHADOWCSMNOBLEND2
float frustumLength=frustumLengths2[index2];float diffRatio=clamp(diff2/frustumLength,0.,1.)*cascadeBlendFactor2;if (index2<(SHADOWCSMNUM_CASCADES2-1) && diffRatio<1.)
{index2+=1;float nextShadow=0.;
#if defined(SHADOWPCF2)
#if defined(SHADOWLOWQUALITY2)
nextShadow=computeShadowWithCSMPCF1(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.x,shadowsInfo2.w);
#elif defined(SHADOWMEDIUMQUALITY2)
nextShadow=computeShadowWithCSMPCF3(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.yz,shadowsInfo2.x,shadowsInfo2.w);
#else
nextShadow=computeShadowWithCSMPCF5(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.yz,shadowsInfo2.x,shadowsInfo2.w);
#endif
#elif defined(SHADOWPCSS2)
#if defined(SHADOWLOWQUALITY2)
nextShadow=computeShadowWithCSMPCSS16(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w,lightSizeUVCorrection2[index2],depthCorrection2[index2],penumbraDarkness2);
#elif defined(SHADOWMEDIUMQUALITY2)
nextShadow=computeShadowWithCSMPCSS32(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w,lightSizeUVCorrection2[index2],depthCorrection2[index2],penumbraDarkness2);
#else
nextShadow=computeShadowWithCSMPCSS64(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w,lightSizeUVCorrection2[index2],depthCorrection2[index2],penumbraDarkness2);
#endif
#else
nextShadow=computeShadowCSM(float(index2),vPositionFromLight2[index2],vDepthMetric2[index2],shadowTexture2,shadowsInfo2.x,shadowsInfo2.w);
#endif
shadow=mix(nextShadow,shadow,diffRatio);
#ifdef SHADOWCSMDEBUG2
shadowDebug2=mix(vec3(nextShadow)*vCascadeColorsMultiplier2[index2],shadowDebug2,diffRatio);
#endif
}
#endif
}
#elif defined(SHADOWCLOSEESM2)
#if defined(SHADOWCUBE2)
shadow=computeShadowWithCloseESMCube(vPositionW,vLightData2.xyz,shadowTexture2,shadowsInfo2.x,shadowsInfo2.z,depthValues2);
#else
shadow=computeShadowWithCloseESM(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.x,shadowsInfo2.z,shadowsInfo2.w);
#endif
#elif defined(SHADOWESM2)
#if defined(SHADOWCUBE2)
shadow=computeShadowWithESMCube(vPositionW,vLightData2.xyz,shadowTexture2,shadowsInfo2.x,shadowsInfo2.z,depthValues2);
#else
shadow=computeShadowWithESM(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.x,shadowsInfo2.z,shadowsInfo2.w);
#endif
#elif defined(SHADOWPOISSON2)
#if defined(SHADOWCUBE2)
shadow=computeShadowWithPoissonSamplingCube(vPositionW,vLightData2.xyz,shadowTexture2,shadowsInfo2.y,shadowsInfo2.x,depthValues2);
#else
shadow=computeShadowWithPoissonSampling(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.x,shadowsInfo2.w);
#endif
#elif defined(SHADOWPCF2)
#if defined(SHADOWLOWQUALITY2)
shadow=computeShadowWithPCF1(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.x,shadowsInfo2.w);
#elif defined(SHADOWMEDIUMQUALITY2)
shadow=computeShadowWithPCF3(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.yz,shadowsInfo2.x,shadowsInfo2.w);
#else
shadow=computeShadowWithPCF5(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.yz,shadowsInfo2.x,shadowsInfo2.w);
#endif
#elif defined(SHADOWPCSS2)
#if defined(SHADOWLOWQUALITY2)
shadow=computeShadowWithPCSS16(vPositionFromLight2,vDepthMetric2,depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w);
#elif defined(SHADOWMEDIUMQUALITY2)
shadow=computeShadowWithPCSS32(vPositionFromLight2,vDepthMetric2,depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w);
#else
shadow=computeShadowWithPCSS64(vPositionFromLight2,vDepthMetric2,depthTexture2,shadowTexture2,shadowsInfo2.y,shadowsInfo2.z,shadowsInfo2.x,shadowsInfo2.w);
#endif
#else
#if defined(SHADOWCUBE2)
shadow=computeShadowCube(vPositionW,vLightData2.xyz,shadowTexture2,shadowsInfo2.x,depthValues2);
#else
shadow=computeShadow(vPositionFromLight2,vDepthMetric2,shadowTexture2,shadowsInfo2.x,shadowsInfo2.w);
#endif
#endif
#ifdef SHADOWONLY
#ifndef SHADOWINUSE
#define SHADOWINUSE
#endif
globalShadow+=shadow;shadowLightCount+=1.0;
#endif
#else
shadow=1.;
#endif
aggShadow+=shadow;numLights+=1.0;
#ifndef SHADOWONLY
#ifdef CUSTOMUSERLIGHTING
diffuseBase+=computeCustomDiffuseLighting(info,diffuseBase,shadow);
#ifdef SPECULARTERM
specularBase+=computeCustomSpecularLighting(info,specularBase,shadow);
#endif
#elif defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED2)
diffuseBase+=lightmapColor.rgb*shadow;
#ifdef SPECULARTERM
#ifndef LIGHTMAPNOSPECULAR2
specularBase+=info.specular*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef CLEARCOAT
#ifndef LIGHTMAPNOSPECULAR2
clearCoatBase+=info.clearCoat.rgb*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef SHEEN
#ifndef LIGHTMAPNOSPECULAR2
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#else
#ifdef SHADOWCSMDEBUG2
diffuseBase+=info.diffuse*shadowDebug2;
#else
diffuseBase+=info.diffuse*shadow;
#endif
#ifdef SS_TRANSLUCENCY
diffuseTransmissionBase+=info.diffuseTransmission*shadow;
#endif
#ifdef SPECULARTERM
specularBase+=info.specular*shadow;
#endif
#ifdef CLEARCOAT
clearCoatBase+=info.clearCoat.rgb*shadow;
#endif
#ifdef SHEEN
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#endif
#endif

#ifdef LIGHT3
#if defined(SHADOWONLY) || defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED3) && defined(LIGHTMAPNOSPECULAR3)
#else
vec4 diffuse3=vLightDiffuse3;
#define CUSTOM_LIGHT3_COLOR 
#if defined(PBR) && defined(CLUSTLIGHT3) && defined(CLUSTLIGHT_BATCH) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData3,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(
lightDataTexture3,
tileMaskTexture3,
vLightData3,
ivec2(vSliceRanges3[sliceIndex]),
viewDirectionW,
normalW,
vPositionW,
surfaceAlbedo,
reflectivityOut
#ifdef IRIDESCENCE
,iridescenceIntensity
#endif
#ifdef SS_TRANSLUCENCY
,subSurfaceOut
#endif
#ifdef SPECULARTERM
,AARoughnessFactors.x
#endif
#ifdef ANISOTROPIC
,anisotropicOut
#endif
#ifdef SHEEN
,sheenOut
#endif
#ifdef CLEARCOAT
,clearcoatOut
#endif
);}
#elif defined(PBR)
#ifdef SPOTLIGHT3
preInfo=computePointAndSpotPreLightingInfo(vLightData3,viewDirectionW,normalW,vPositionW);
#elif defined(POINTLIGHT3)
preInfo=computePointAndSpotPreLightingInfo(vLightData3,viewDirectionW,normalW,vPositionW);
#elif defined(HEMILIGHT3)
preInfo=computeHemisphericPreLightingInfo(vLightData3,viewDirectionW,normalW);
#elif defined(DIRLIGHT3)
preInfo=computeDirectionalPreLightingInfo(vLightData3,viewDirectionW,normalW);
#elif defined(AREALIGHT3) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE3)
preInfo=computeAreaPreLightingInfoWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture3,viewDirectionW,normalW,vPositionW,vLightData3,vLightWidth3.xyz,vLightHeight3.xyz,roughness);
#else
preInfo=computeAreaPreLightingInfo(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData3,vLightWidth3.xyz,vLightHeight3.xyz,roughness);
#endif
#endif
preInfo.NdotV=NdotV;
#ifdef SPOTLIGHT3
#ifdef LIGHT_FALLOFF_GLTF3
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff3.y);
#ifdef IESLIGHTTEXTURE3
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection3.xyz,preInfo.L,iesLightTexture3);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_GLTF(vLightDirection3.xyz,preInfo.L,vLightFalloff3.z,vLightFalloff3.w);
#endif
#elif defined(LIGHT_FALLOFF_PHYSICAL3)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#ifdef IESLIGHTTEXTURE3
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection3.xyz,preInfo.L,iesLightTexture3);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Physical(vLightDirection3.xyz,preInfo.L,vLightDirection3.w);
#endif
#elif defined(LIGHT_FALLOFF_STANDARD3)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff3.x);
#ifdef IESLIGHTTEXTURE3
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection3.xyz,preInfo.L,iesLightTexture3);
#else
preInfo.attenuation*=computeDirectionalLightFalloff_Standard(vLightDirection3.xyz,preInfo.L,vLightDirection3.w,vLightData3.w);
#endif
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff3.x,vLightFalloff3.y);
#ifdef IESLIGHTTEXTURE3
preInfo.attenuation*=computeDirectionalLightFalloff_IES(vLightDirection3.xyz,preInfo.L,iesLightTexture3);
#else
preInfo.attenuation*=computeDirectionalLightFalloff(vLightDirection3.xyz,preInfo.L,vLightDirection3.w,vLightData3.w,vLightFalloff3.z,vLightFalloff3.w);
#endif
#endif
#elif defined(POINTLIGHT3)
#ifdef LIGHT_FALLOFF_GLTF3
preInfo.attenuation=computeDistanceLightFalloff_GLTF(preInfo.lightDistanceSquared,vLightFalloff3.y);
#elif defined(LIGHT_FALLOFF_PHYSICAL3)
preInfo.attenuation=computeDistanceLightFalloff_Physical(preInfo.lightDistanceSquared);
#elif defined(LIGHT_FALLOFF_STANDARD3)
preInfo.attenuation=computeDistanceLightFalloff_Standard(preInfo.lightOffset,vLightFalloff3.x);
#else
preInfo.attenuation=computeDistanceLightFalloff(preInfo.lightOffset,preInfo.lightDistanceSquared,vLightFalloff3.x,vLightFalloff3.y);
#endif
#else
preInfo.attenuation=1.0;
#endif
#if defined(HEMILIGHT3)
preInfo.roughness=roughness;
#elif defined(AREALIGHT3) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
preInfo.roughness=roughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(roughness,vLightSpecular3.a,preInfo.lightDistance);
#endif
preInfo.diffuseRoughness=diffuseRoughness;preInfo.surfaceAlbedo=surfaceAlbedo;
#ifdef IRIDESCENCE
preInfo.iridescenceIntensity=iridescenceIntensity;
#endif
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission=vec3(0.0);
#endif
#ifdef HEMILIGHT3
info.diffuse=computeHemisphericDiffuseLighting(preInfo,diffuse3.rgb,vLightGround3);
#elif defined(AREALIGHT3) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.diffuse=computeAreaDiffuseLighting(preInfo,diffuse3.rgb);
#elif defined(SS_TRANSLUCENCY)
#ifndef SS_TRANSLUCENCY_LEGACY
info.diffuse=computeDiffuseLighting(preInfo,diffuse3.rgb)*(1.0-subSurfaceOut.translucencyIntensity);info.diffuseTransmission=computeDiffuseTransmittedLighting(preInfo,diffuse3.rgb,subSurfaceOut.transmittance); 
#else
info.diffuse=computeDiffuseTransmittedLighting(preInfo,diffuse3.rgb,subSurfaceOut.transmittance);
#endif
#else
info.diffuse=computeDiffuseLighting(preInfo,diffuse3.rgb);
#endif
#ifdef SPECULARTERM
#if defined(AREALIGHT3) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
info.specular=computeAreaSpecularLighting(preInfo,vLightSpecular3.rgb,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#else
#if (CONDUCTOR_SPECULAR_MODEL==CONDUCTOR_SPECULAR_MODEL_OPENPBR)
{vec3 metalFresnel=reflectivityOut.specularWeight*getF82Specular(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90,reflectivityOut.roughness);vec3 dielectricFresnel=fresnelSchlickGGX(preInfo.VdotH,reflectivityOut.dielectricColorF0,reflectivityOut.colorReflectanceF90);coloredFresnel=mix(dielectricFresnel,metalFresnel,reflectivityOut.metallic);}
#else
coloredFresnel=fresnelSchlickGGX(preInfo.VdotH,clearcoatOut.specularEnvironmentR0,reflectivityOut.colorReflectanceF90);
#endif
#ifndef LEGACY_SPECULAR_ENERGY_CONSERVATION
{float NdotH=dot(normalW,preInfo.H);vec3 fresnel=fresnelSchlickGGX(NdotH,vec3(reflectanceF0),specularEnvironmentR90);info.diffuse*=(vec3(1.0)-fresnel);}
#endif
#ifdef ANISOTROPIC
info.specular=computeAnisotropicSpecularLighting(preInfo,viewDirectionW,normalW,anisotropicOut.anisotropicTangent,anisotropicOut.anisotropicBitangent,anisotropicOut.anisotropy,clearcoatOut.specularEnvironmentR0,specularEnvironmentR90,AARoughnessFactors.x,diffuse3.rgb);
#else
info.specular=computeSpecularLighting(preInfo,normalW,clearcoatOut.specularEnvironmentR0,coloredFresnel,AARoughnessFactors.x,diffuse3.rgb);
#endif
#endif
#endif
#ifndef AREALIGHT3
#ifdef SHEEN
#ifdef SHEEN_LINKWITHALBEDO
preInfo.roughness=sheenOut.sheenIntensity;
#else
#ifdef HEMILIGHT3
preInfo.roughness=sheenOut.sheenRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(sheenOut.sheenRoughness,vLightSpecular3.a,preInfo.lightDistance);
#endif
#endif
info.sheen=computeSheenLighting(preInfo,normalW,sheenOut.sheenColor,specularEnvironmentR90,AARoughnessFactors.x,diffuse3.rgb);
#endif
#ifdef CLEARCOAT
#ifdef HEMILIGHT3
preInfo.roughness=clearcoatOut.clearCoatRoughness;
#else
preInfo.roughness=adjustRoughnessFromLightProperties(clearcoatOut.clearCoatRoughness,vLightSpecular3.a,preInfo.lightDistance);
#endif
info.clearCoat=computeClearCoatLighting(preInfo,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatAARoughnessFactors.x,clearcoatOut.clearCoatIntensity,diffuse3.rgb);
#ifdef CLEARCOAT_TINT
absorption=computeClearCoatLightingAbsorption(clearcoatOut.clearCoatNdotVRefract,preInfo.L,clearcoatOut.clearCoatNormalW,clearcoatOut.clearCoatColor,clearcoatOut.clearCoatThickness,clearcoatOut.clearCoatIntensity);info.diffuse*=absorption;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=absorption;
#endif
#ifdef SPECULARTERM
info.specular*=absorption;
#endif
#endif
info.diffuse*=info.clearCoat.w;
#ifdef SS_TRANSLUCENCY
info.diffuseTransmission*=info.clearCoat.w;
#endif
#ifdef SPECULARTERM
info.specular*=info.clearCoat.w;
#endif
#ifdef SHEEN
info.sheen*=info.clearCoat.w;
#endif
#endif
#endif
#else
#ifdef SPOTLIGHT3
#ifdef IESLIGHTTEXTURE3
info=computeIESSpotLighting(viewDirectionW,normalW,vLightData3,vLightDirection3,diffuse3.rgb,vLightSpecular3.rgb,diffuse3.a,glossiness,iesLightTexture3);
#else
info=computeSpotLighting(viewDirectionW,normalW,vLightData3,vLightDirection3,diffuse3.rgb,vLightSpecular3.rgb,diffuse3.a,glossiness);
#endif
#elif defined(HEMILIGHT3)
info=computeHemisphericLighting(viewDirectionW,normalW,vLightData3,diffuse3.rgb,vLightSpecular3.rgb,vLightGround3,glossiness);
#elif defined(POINTLIGHT3) || defined(DIRLIGHT3)
info=computeLighting(viewDirectionW,normalW,vLightData3,diffuse3.rgb,vLightSpecular3.rgb,diffuse3.a,glossiness);
#elif defined(AREALIGHT3) && defined(AREALIGHTUSED) && defined(AREALIGHTSUPPORTED)
#if defined(RECTAREALIGHTEMISSIONTEXTURE3)
info=computeAreaLightingWithTexture(areaLightsLTC1Sampler,areaLightsLTC2Sampler,rectAreaLightEmissionTexture3,viewDirectionW,normalW,vPositionW,vLightData3.xyz,vLightWidth3.rgb,vLightHeight3.rgb,diffuse3.rgb,vLightSpecular3.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#else
info=computeAreaLighting(areaLightsLTC1Sampler,areaLightsLTC2Sampler,viewDirectionW,normalW,vPositionW,vLightData3.xyz,vLightWidth3.rgb,vLightHeight3.rgb,diffuse3.rgb,vLightSpecular3.rgb,
#ifdef AREALIGHTNOROUGHTNESS
0.5
#else
vReflectionInfos.y
#endif
#endif
);
#elif defined(CLUSTLIGHT3) && CLUSTLIGHT_BATCH>0
{int sliceIndex=min(getClusteredSliceIndex(vSliceData3,vViewDepth),CLUSTLIGHT_SLICES-1);info=computeClusteredLighting(lightDataTexture3,tileMaskTexture3,viewDirectionW,normalW,vLightData3,ivec2(vSliceRanges3[sliceIndex]),glossiness);}
#endif
#endif
#ifdef PROJECTEDLIGHTTEXTURE3
info.diffuse*=computeProjectionTextureDiffuseLighting(projectionLightTexture3,textureProjectionMatrix3,vPositionW);
#endif
#endif
#ifdef SHADOW3
#ifdef SHADOWCSM3
for (int i=0; i<SHADOWCSMNUM_CASCADES3; i++)
{
#ifdef SHADOWCSM_RIGHTHANDED3
diff3=viewFrustumZ3[i]+vPositionFromCamera3.z;
#else
diff3=viewFrustumZ3[i]-vPositionFromCamera3.z;
#endif
if (diff3>=0.) {index3=i;break;}}
#ifdef SHADOWCSMUSESHADOWMAXZ3
if (index3>=0)
#endif
{
#if defined(SHADOWPCF3)
#if defined(SHADOWLOWQUALITY3)
shadow=computeShadowWithCSMPCF1(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.x,shadowsInfo3.w);
#elif defined(SHADOWMEDIUMQUALITY3)
shadow=computeShadowWithCSMPCF3(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.yz,shadowsInfo3.x,shadowsInfo3.w);
#else
shadow=computeShadowWithCSMPCF5(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.yz,shadowsInfo3.x,shadowsInfo3.w);
#endif
#elif defined(SHADOWPCSS3)
#if defined(SHADOWLOWQUALITY3)
shadow=computeShadowWithCSMPCSS16(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w,lightSizeUVCorrection3[index3],depthCorrection3[index3],penumbraDarkness3);
#elif defined(SHADOWMEDIUMQUALITY3)
shadow=computeShadowWithCSMPCSS32(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w,lightSizeUVCorrection3[index3],depthCorrection3[index3],penumbraDarkness3);
#else
shadow=computeShadowWithCSMPCSS64(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w,lightSizeUVCorrection3[index3],depthCorrection3[index3],penumbraDarkness3);
#endif
#else
shadow=computeShadowCSM(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.x,shadowsInfo3.w);
#endif
#ifdef SHADOWCSMDEBUG3
shadowDebug3=vec3(shadow)*vCascadeColorsMultiplier3[index3];
#endif
#ifndef SHADOWCSMNOBLEND3
float frustumLength=frustumLengths3[index3];float diffRatio=clamp(diff3/frustumLength,0.,1.)*cascadeBlendFactor3;if (index3<(SHADOWCSMNUM_CASCADES3-1) && diffRatio<1.)
{index3+=1;float nextShadow=0.;
#if defined(SHADOWPCF3)
#if defined(SHADOWLOWQUALITY3)
nextShadow=computeShadowWithCSMPCF1(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.x,shadowsInfo3.w);
#elif defined(SHADOWMEDIUMQUALITY3)
nextShadow=computeShadowWithCSMPCF3(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.yz,shadowsInfo3.x,shadowsInfo3.w);
#else
nextShadow=computeShadowWithCSMPCF5(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.yz,shadowsInfo3.x,shadowsInfo3.w);
#endif
#elif defined(SHADOWPCSS3)
#if defined(SHADOWLOWQUALITY3)
nextShadow=computeShadowWithCSMPCSS16(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w,lightSizeUVCorrection3[index3],depthCorrection3[index3],penumbraDarkness3);
#elif defined(SHADOWMEDIUMQUALITY3)
nextShadow=computeShadowWithCSMPCSS32(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w,lightSizeUVCorrection3[index3],depthCorrection3[index3],penumbraDarkness3);
#else
nextShadow=computeShadowWithCSMPCSS64(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w,lightSizeUVCorrection3[index3],depthCorrection3[index3],penumbraDarkness3);
#endif
#else
nextShadow=computeShadowCSM(float(index3),vPositionFromLight3[index3],vDepthMetric3[index3],shadowTexture3,shadowsInfo3.x,shadowsInfo3.w);
#endif
shadow=mix(nextShadow,shadow,diffRatio);
#ifdef SHADOWCSMDEBUG3
shadowDebug3=mix(vec3(nextShadow)*vCascadeColorsMultiplier3[index3],shadowDebug3,diffRatio);
#endif
}
#endif
}
#elif defined(SHADOWCLOSEESM3)
#if defined(SHADOWCUBE3)
shadow=computeShadowWithCloseESMCube(vPositionW,vLightData3.xyz,shadowTexture3,shadowsInfo3.x,shadowsInfo3.z,depthValues3);
#else
shadow=computeShadowWithCloseESM(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.x,shadowsInfo3.z,shadowsInfo3.w);
#endif
#elif defined(SHADOWESM3)
#if defined(SHADOWCUBE3)
shadow=computeShadowWithESMCube(vPositionW,vLightData3.xyz,shadowTexture3,shadowsInfo3.x,shadowsInfo3.z,depthValues3);
#else
shadow=computeShadowWithESM(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.x,shadowsInfo3.z,shadowsInfo3.w);
#endif
#elif defined(SHADOWPOISSON3)
#if defined(SHADOWCUBE3)
shadow=computeShadowWithPoissonSamplingCube(vPositionW,vLightData3.xyz,shadowTexture3,shadowsInfo3.y,shadowsInfo3.x,depthValues3);
#else
shadow=computeShadowWithPoissonSampling(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.x,shadowsInfo3.w);
#endif
#elif defined(SHADOWPCF3)
#if defined(SHADOWLOWQUALITY3)
shadow=computeShadowWithPCF1(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.x,shadowsInfo3.w);
#elif defined(SHADOWMEDIUMQUALITY3)
shadow=computeShadowWithPCF3(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.yz,shadowsInfo3.x,shadowsInfo3.w);
#else
shadow=computeShadowWithPCF5(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.yz,shadowsInfo3.x,shadowsInfo3.w);
#endif
#elif defined(SHADOWPCSS3)
#if defined(SHADOWLOWQUALITY3)
shadow=computeShadowWithPCSS16(vPositionFromLight3,vDepthMetric3,depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w);
#elif defined(SHADOWMEDIUMQUALITY3)
shadow=computeShadowWithPCSS32(vPositionFromLight3,vDepthMetric3,depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w);
#else
shadow=computeShadowWithPCSS64(vPositionFromLight3,vDepthMetric3,depthTexture3,shadowTexture3,shadowsInfo3.y,shadowsInfo3.z,shadowsInfo3.x,shadowsInfo3.w);
#endif
#else
#if defined(SHADOWCUBE3)
shadow=computeShadowCube(vPositionW,vLightData3.xyz,shadowTexture3,shadowsInfo3.x,depthValues3);
#else
shadow=computeShadow(vPositionFromLight3,vDepthMetric3,shadowTexture3,shadowsInfo3.x,shadowsInfo3.w);
#endif
#endif
#ifdef SHADOWONLY
#ifndef SHADOWINUSE
#define SHADOWINUSE
#endif
globalShadow+=shadow;shadowLightCount+=1.0;
#endif
#else
shadow=1.;
#endif
aggShadow+=shadow;numLights+=1.0;
#ifndef SHADOWONLY
#ifdef CUSTOMUSERLIGHTING
diffuseBase+=computeCustomDiffuseLighting(info,diffuseBase,shadow);
#ifdef SPECULARTERM
specularBase+=computeCustomSpecularLighting(info,specularBase,shadow);
#endif
#elif defined(LIGHTMAP) && defined(LIGHTMAPEXCLUDED3)
diffuseBase+=lightmapColor.rgb*shadow;
#ifdef SPECULARTERM
#ifndef LIGHTMAPNOSPECULAR3
specularBase+=info.specular*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef CLEARCOAT
#ifndef LIGHTMAPNOSPECULAR3
clearCoatBase+=info.clearCoat.rgb*shadow*lightmapColor.rgb;
#endif
#endif
#ifdef SHEEN
#ifndef LIGHTMAPNOSPECULAR3
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#else
#ifdef SHADOWCSMDEBUG3
diffuseBase+=info.diffuse*shadowDebug3;
#else
diffuseBase+=info.diffuse*shadow;
#endif
#ifdef SS_TRANSLUCENCY
diffuseTransmissionBase+=info.diffuseTransmission*shadow;
#endif
#ifdef SPECULARTERM
specularBase+=info.specular*shadow;
#endif
#ifdef CLEARCOAT
clearCoatBase+=info.clearCoat.rgb*shadow;
#endif
#ifdef SHEEN
sheenBase+=info.sheen.rgb*shadow;
#endif
#endif
#endif
#endif


aggShadow=aggShadow/numLights;vec4 refractionColor=vec4(0.,0.,0.,1.);
#ifdef REFRACTION
vec3 refractionVector=normalize(refract(-viewDirectionW,normalW,vRefractionInfos.y));
#ifdef REFRACTIONMAP_3D
#ifdef USE_LOCAL_REFRACTIONMAP_CUBIC
refractionVector=parallaxCorrectNormal(vPositionW,refractionVector,vRefractionSize,vRefractionPosition);
#endif
refractionVector.y=refractionVector.y*vRefractionInfos.w;vec4 refractionLookup=textureCube(refractionCubeSampler,refractionVector);if (dot(refractionVector,viewDirectionW)<1.0) {refractionColor=refractionLookup;}
#else
vec3 vRefractionUVW=vec3(refractionMatrix*(view*vec4(vPositionW+refractionVector*vRefractionInfos.z,1.0)));vec2 refractionCoords=vRefractionUVW.xy/vRefractionUVW.z;refractionCoords.y=1.0-refractionCoords.y;refractionColor=texture2D(refraction2DSampler,refractionCoords);
#endif
#ifdef RGBDREFRACTION
refractionColor.rgb=fromRGBD(refractionColor);
#endif
#ifdef IS_REFRACTION_LINEAR
refractionColor.rgb=toGammaSpace(refractionColor.rgb);
#endif
refractionColor.rgb*=vRefractionInfos.x;
#endif
vec4 reflectionColor=vec4(0.,0.,0.,1.);
#ifdef REFLECTION
vec3 vReflectionUVW=computeReflectionCoords(vec4(vPositionW,1.0),normalW);
#ifdef REFLECTIONMAP_OPPOSITEZ
vReflectionUVW.z*=-1.0;
#endif
#ifdef REFLECTIONMAP_3D
#ifdef ROUGHNESS
float bias=vReflectionInfos.y;
#ifdef SPECULARTERM
#ifdef SPECULAR
#ifdef GLOSSINESS
bias*=(1.0-specularMapColor.a);
#endif
#endif
#endif
reflectionColor=textureCube(reflectionCubeSampler,vReflectionUVW,bias);
#else
reflectionColor=textureCube(reflectionCubeSampler,vReflectionUVW);
#endif
#else
vec2 coords=vReflectionUVW.xy;
#ifdef REFLECTIONMAP_PROJECTION
coords/=vReflectionUVW.z;
#endif
coords.y=1.0-coords.y;reflectionColor=texture2D(reflection2DSampler,coords);
#endif
#ifdef RGBDREFLECTION
reflectionColor.rgb=fromRGBD(reflectionColor);
#endif
#ifdef IS_REFLECTION_LINEAR
reflectionColor.rgb=toGammaSpace(reflectionColor.rgb);
#endif
reflectionColor.rgb*=vReflectionInfos.x;
#ifdef REFLECTIONFRESNEL
float reflectionFresnelTerm=computeFresnelTerm(viewDirectionW,normalW,reflectionRightColor.a,reflectionLeftColor.a);
#ifdef REFLECTIONFRESNELFROMSPECULAR
#ifdef SPECULARTERM
reflectionColor.rgb*=specularColor.rgb*(1.0-reflectionFresnelTerm)+reflectionFresnelTerm*reflectionRightColor.rgb;
#else
reflectionColor.rgb*=reflectionLeftColor.rgb*(1.0-reflectionFresnelTerm)+reflectionFresnelTerm*reflectionRightColor.rgb;
#endif
#else
reflectionColor.rgb*=reflectionLeftColor.rgb*(1.0-reflectionFresnelTerm)+reflectionFresnelTerm*reflectionRightColor.rgb;
#endif
#endif
#endif
#ifdef REFRACTIONFRESNEL
float refractionFresnelTerm=computeFresnelTerm(viewDirectionW,normalW,refractionRightColor.a,refractionLeftColor.a);refractionColor.rgb*=refractionLeftColor.rgb*(1.0-refractionFresnelTerm)+refractionFresnelTerm*refractionRightColor.rgb;
#endif
#ifndef DEPTHPREPASS
#ifdef OPACITY
vec4 opacityMap=TEXRD(opacitySampler,vOpacityUV+uvOffset);
#ifdef OPACITYRGB
opacityMap.rgb=opacityMap.rgb*vec3(0.3,0.59,0.11);alpha*=(opacityMap.x+opacityMap.y+opacityMap.z)* vOpacityInfos.y;
#else
alpha*=opacityMap.a*vOpacityInfos.y;
#endif
#endif
#if defined(VERTEXALPHA) || defined(INSTANCESCOLOR) && defined(INSTANCES)
alpha*=vColor.a;
#endif
#ifdef OPACITYFRESNEL
float opacityFresnelTerm=computeFresnelTerm(viewDirectionW,normalW,opacityParts.z,opacityParts.w);alpha+=opacityParts.x*(1.0-opacityFresnelTerm)+opacityFresnelTerm*opacityParts.y;
#endif
#ifdef ALPHATEST
#ifdef ALPHATEST_AFTERALLALPHACOMPUTATIONS
if (alpha<alphaCutOff)
discard;
#endif
#ifndef ALPHABLEND
alpha=1.0;
#endif
#endif

#endif
vec3 emissiveColor=vEmissiveColor;
#ifdef EMISSIVE
emissiveColor+=TEXRD(emissiveSampler,vEmissiveUV+uvOffset).rgb*vEmissiveInfos.y;
#endif
#ifdef EMISSIVEFRESNEL
float emissiveFresnelTerm=computeFresnelTerm(viewDirectionW,normalW,emissiveRightColor.a,emissiveLeftColor.a);emissiveColor*=emissiveLeftColor.rgb*(1.0-emissiveFresnelTerm)+emissiveFresnelTerm*emissiveRightColor.rgb;
#endif
#ifdef DIFFUSEFRESNEL
float diffuseFresnelTerm=computeFresnelTerm(viewDirectionW,normalW,diffuseRightColor.a,diffuseLeftColor.a);diffuseBase*=diffuseLeftColor.rgb*(1.0-diffuseFresnelTerm)+diffuseFresnelTerm*diffuseRightColor.rgb;
#endif
#ifdef EMISSIVEASILLUMINATION
vec3 finalDiffuse=clamp(diffuseBase*diffuseColor+vAmbientColor,0.0,1.0)*baseColor.rgb;
#else
#ifdef LINKEMISSIVEWITHDIFFUSE
vec3 finalDiffuse=clamp((diffuseBase+emissiveColor)*diffuseColor+vAmbientColor,0.0,1.0)*baseColor.rgb;
#else
vec3 finalDiffuse=clamp(diffuseBase*diffuseColor+emissiveColor+vAmbientColor,0.0,1.0)*baseColor.rgb;
#endif
#endif
#ifdef SPECULARTERM
vec3 finalSpecular=specularBase*specularColor;
#ifdef SPECULAROVERALPHA
alpha=clamp(alpha+dot(finalSpecular,vec3(0.3,0.59,0.11)),0.,1.);
#endif
#else
vec3 finalSpecular=vec3(0.0);
#endif
#ifdef REFLECTIONOVERALPHA
alpha=clamp(alpha+dot(reflectionColor.rgb,vec3(0.3,0.59,0.11)),0.,1.);
#endif
#ifdef EMISSIVEASILLUMINATION
vec4 color=vec4(clamp(finalDiffuse*baseAmbientColor+finalSpecular+reflectionColor.rgb+emissiveColor+refractionColor.rgb,0.0,1.0),alpha);
#else
vec4 color=vec4(finalDiffuse*baseAmbientColor+finalSpecular+reflectionColor.rgb+refractionColor.rgb,alpha);
#endif
#ifdef LIGHTMAP
#ifndef LIGHTMAPEXCLUDED
#ifdef USELIGHTMAPASSHADOWMAP
color.rgb*=lightmapColor.rgb;
#else
color.rgb+=lightmapColor.rgb;
#endif
#endif
#endif
#define CUSTOM_FRAGMENT_BEFORE_FOG
color.rgb=max(color.rgb,0.);
#ifdef LOGARITHMICDEPTH
gl_FragDepthEXT=log2(vFragmentDepth)*logarithmicDepthConstant*0.5;
#endif

#ifdef FOG
float fog=CalcFogFactor();
#ifdef PBR
fog=toLinearSpace(fog);
#endif
color.rgb=mix(vFogColor,color.rgb,fog);
#endif

#ifdef IMAGEPROCESSINGPOSTPROCESS
color.rgb=toLinearSpace(color.rgb);
#else
#ifdef IMAGEPROCESSING
color.rgb=toLinearSpace(color.rgb);color=applyImageProcessing(color);
#endif
#endif
color.a*=visibility;
#ifdef PREMULTIPLYALPHA
color.rgb*=color.a;
#endif
#define CUSTOM_FRAGMENT_BEFORE_FRAGCOLOR
#ifdef PREPASS
#if SCENE_MRT_COUNT>0
#ifdef ALPHATEST
float writeGeometryInfo=1.0;
#else
float writeGeometryInfo=color.a>0.4 ? 1.0 : 0.0;
#endif
#ifdef PREPASS_COLOR
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_COLOR_INDEX,color); 
#endif
#ifdef PREPASS_POSITION
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_POSITION_INDEX,vec4(vPositionW,writeGeometryInfo));
#endif
#ifdef PREPASS_OBJECT_ID
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_OBJECT_ID_INDEX,encodeObjectId(objectId)*writeGeometryInfo);
#endif
#ifdef PREPASS_MESH_BLEND_TAG
meshBlendTagOutput=writeGeometryInfo>0.0 ? uvec4(uint(meshBlendTag),0u,0u,0u) : uvec4(0u);
#endif
#ifdef PREPASS_LOCAL_POSITION
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_LOCAL_POSITION_INDEX,vec4(vPosition,writeGeometryInfo));
#endif
#if defined(PREPASS_VELOCITY)
vec2 a=(vCurrentPosition.xy/vCurrentPosition.w)*0.5+0.5;vec2 b=(vPreviousPosition.xy/vPreviousPosition.w)*0.5+0.5;vec2 velocity=abs(a-b);velocity=vec2(pow(velocity.x,1.0/3.0),pow(velocity.y,1.0/3.0))*sign(a-b)*0.5+0.5;WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_VELOCITY_INDEX,vec4(velocity,0.0,writeGeometryInfo));
#elif defined(PREPASS_VELOCITY_LINEAR)
vec2 velocity=vec2(0.5)*((vPreviousPosition.xy/vPreviousPosition.w)-(vCurrentPosition.xy/vCurrentPosition.w));WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_VELOCITY_LINEAR_INDEX,vec4(velocity,0.0,writeGeometryInfo));
#endif
#ifdef PREPASS_IRRADIANCE
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_IRRADIANCE_INDEX,vec4(0.0,0.0,0.0,writeGeometryInfo)); 
#endif
#ifdef PREPASS_DEPTH
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_DEPTH_INDEX,vec4(vViewPos.z,0.0,0.0,writeGeometryInfo)); 
#endif
#ifdef PREPASS_SCREENSPACE_DEPTH
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_SCREENSPACE_DEPTH_INDEX,vec4(gl_FragCoord.z,0.0,0.0,writeGeometryInfo));
#endif
#ifdef PREPASS_NORMALIZED_VIEW_DEPTH
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_NORMALIZED_VIEW_DEPTH_INDEX,vec4(vNormViewDepth,0.0,0.0,writeGeometryInfo));
#endif
#ifdef PREPASS_NORMAL
#ifdef PREPASS_NORMAL_WORLDSPACE
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_NORMAL_INDEX,vec4(normalW,writeGeometryInfo));
#else
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_NORMAL_INDEX,vec4(normalize((view*vec4(normalW,0.0)).rgb),writeGeometryInfo));
#endif
#endif
#ifdef PREPASS_WORLD_NORMAL
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_WORLD_NORMAL_INDEX,vec4(normalW*0.5+0.5,writeGeometryInfo));
#endif
#ifdef PREPASS_ALBEDO
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_ALBEDO_INDEX,vec4(baseColor.rgb,writeGeometryInfo));
#endif
#ifdef PREPASS_ALBEDO_SQRT
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_ALBEDO_SQRT_INDEX,vec4(sqrt(baseColor.rgb),writeGeometryInfo));
#endif
#ifdef PREPASS_REFLECTIVITY
#if defined(SPECULAR)
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_REFLECTIVITY_INDEX,vec4(toLinearSpace(specularMapColor))*writeGeometryInfo); 
#else
WRITE_GEOMETRY_FRAGMENT_OUTPUT(PREPASS_REFLECTIVITY_INDEX,vec4(toLinearSpace(specularColor),1.0)*writeGeometryInfo);
#endif
#endif
#endif
#endif
#if !defined(PREPASS) || defined(WEBGL2)
gl_FragColor=color;
#endif
#ifdef ORDER_INDEPENDENT_TRANSPARENCY
float fragDepth=gl_FragCoord.z; 
#ifdef ORDER_INDEPENDENT_TRANSPARENCY_16BITS
uint halfFloat=packHalf2x16(vec2(fragDepth));vec2 full=unpackHalf2x16(halfFloat);fragDepth=full.x;
#endif
ivec2 fragCoord=ivec2(gl_FragCoord.xy);vec2 lastDepth=texelFetch(oitDepthSampler,fragCoord,0).rg;vec4 lastFrontColor=texelFetch(oitFrontColorSampler,fragCoord,0);depth.rg=vec2(-MAX_DEPTH);frontColor=lastFrontColor;backColor=vec4(0.0);
#ifdef USE_REVERSE_DEPTHBUFFER
float furthestDepth=-lastDepth.x;float nearestDepth=lastDepth.y;
#else
float nearestDepth=-lastDepth.x;float furthestDepth=lastDepth.y;
#endif
float alphaMultiplier=1.0-lastFrontColor.a;
#ifdef USE_REVERSE_DEPTHBUFFER
if (fragDepth>nearestDepth || fragDepth<furthestDepth) {
#else
if (fragDepth<nearestDepth || fragDepth>furthestDepth) {
#endif
return;}
#ifdef USE_REVERSE_DEPTHBUFFER
if (fragDepth<nearestDepth && fragDepth>furthestDepth) {
#else
if (fragDepth>nearestDepth && fragDepth<furthestDepth) {
#endif
depth.rg=vec2(-fragDepth,fragDepth);return;}
#endif

#if ORDER_INDEPENDENT_TRANSPARENCY
if (fragDepth==nearestDepth) {frontColor.rgb+=color.rgb*color.a*alphaMultiplier;frontColor.a=1.0-alphaMultiplier*(1.0-color.a);} else {backColor+=color;}
#endif
#define CUSTOM_FRAGMENT_MAIN_END
}
