// source: three@0.187.0 src/renderers/shaders/ShaderLib/backgroundCube.glsl.js (fragment)
// license: MIT
// verbatim: lines 32-46, lines 50-110
// ShaderMaterial (backgroundCube): scene background from a PMREM cube map with blurriness (textureLod) (backgroundCube ShaderLib).
// wrapper: #version 330, three.js WebGLProgram prefix for WebGL2 (#define varying in, texture2D texture, gl_FragColor pc_fragColor), the material defines and the built-in uniforms it uses (#version 300 es in three.js)
// prefix chunks copied verbatim first: <colorspace_pars_fragment>
// #include chunks inlined verbatim as three.js resolves them: <envmap_common_pars_fragment>, <tonemapping_fragment>, <colorspace_fragment> (src/renderers/shaders/ShaderChunk/)
// light counts substituted and #pragma unroll_loop loops unrolled as WebGLProgram does (replaceLightNums, unrollLoops)
// material configuration (WebGLProgram defines): USE_ENVMAP, ENVMAP_TYPE_PMREM, ENVMAP_MAX_LOD 8.0, ENVMAP_SIZE 256.0; sRGB output
#version 330
#define varying in
layout(location = 0) out highp vec4 pc_fragColor;
#define gl_FragColor pc_fragColor
#define gl_FragDepthEXT gl_FragDepth
#define texture2D texture
#define textureCube texture
#define texture2DProj textureProj
#define texture2DLodEXT textureLod
#define texture2DProjLodEXT textureProjLod
#define textureCubeLodEXT textureLod
#define texture2DGradEXT textureGrad
#define texture2DProjGradEXT textureProjGrad
#define textureCubeGradEXT textureGrad
precision highp float;
precision highp int;
#define HIGH_PRECISION
#define SHADER_TYPE ShaderMaterial
#define USE_ENVMAP
#define ENVMAP_TYPE_PMREM
#define ENVMAP_MAX_LOD 8.0
#define ENVMAP_SIZE 256.0


vec4 LinearTransferOETF( in vec4 value ) {
	return value;
}

vec4 sRGBTransferEOTF( in vec4 value ) {
	return vec4( mix( pow( value.rgb * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), value.rgb * 0.0773993808, vec3( lessThanEqual( value.rgb, vec3( 0.04045 ) ) ) ), value.a );
}

vec4 sRGBTransferOETF( in vec4 value ) {
	return vec4( mix( pow( value.rgb, vec3( 0.41666 ) ) * 1.055 - vec3( 0.055 ), value.rgb * 12.92, vec3( lessThanEqual( value.rgb, vec3( 0.0031308 ) ) ) ), value.a );
}


vec4 linearToOutputTexel( vec4 value ) {
	return sRGBTransferOETF( vec4( mat3( 1.0000,0.0000,0.0000,0.0000,1.0000,0.0000,0.0000,0.0000,1.0000 ) * value.rgb, value.a ) );
}


uniform float backgroundBlurriness;
uniform float backgroundIntensity;
uniform mat3 backgroundRotation;

varying vec3 vWorldDirection;


#ifdef USE_ENVMAP

	uniform float envMapIntensity;
	uniform mat3 envMapRotation;
	uniform samplerCube envMap;

	#ifdef ENVMAP_TYPE_PMREM

		// Invert PMREMGenerator.lodToRoughness(). Matches Filament's perceptualRoughnessToLod().
		// https://github.com/google/filament/blob/main/shaders/src/surface_light_indirect.fs
		float roughnessToMip( const in float roughness ) {

			float r = clamp( roughness, 0.0, 1.0 );

			return ENVMAP_MAX_LOD * r * ( 2.0 - r );

		}

	#endif

#endif


void main() {

	#ifdef ENVMAP_TYPE_PMREM

		vec4 texColor = textureLod( envMap, backgroundRotation * vWorldDirection, roughnessToMip( backgroundBlurriness ) );

	#else

		vec4 texColor = textureCube( envMap, backgroundRotation * vWorldDirection );

	#endif

	texColor.rgb *= backgroundIntensity;

	gl_FragColor = texColor;


#if defined( TONE_MAPPING )

	gl_FragColor.rgb = toneMapping( gl_FragColor.rgb );

#endif


gl_FragColor = linearToOutputTexel( gl_FragColor );


}
