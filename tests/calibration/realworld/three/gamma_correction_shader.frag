// source: three@0.187.0 examples/jsm/shaders/GammaCorrectionShader.js (GammaCorrectionShader.fragmentShader)
// license: MIT
// verbatim: lines 11-38
// GammaCorrectionShader.fragmentShader: gamma correction: linear to sRGB output.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
// prefix chunks copied verbatim first: <colorspace_pars_fragment>
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


vec4 LinearTransferOETF( in vec4 value ) {
	return value;
}

vec4 sRGBTransferEOTF( in vec4 value ) {
	return vec4( mix( pow( value.rgb * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), value.rgb * 0.0773993808, vec3( lessThanEqual( value.rgb, vec3( 0.04045 ) ) ) ), value.a );
}

vec4 sRGBTransferOETF( in vec4 value ) {
	return vec4( mix( pow( value.rgb, vec3( 0.41666 ) ) * 1.055 - vec3( 0.055 ), value.rgb * 12.92, vec3( lessThanEqual( value.rgb, vec3( 0.0031308 ) ) ) ), value.a );
}




		uniform sampler2D tDiffuse;

		varying vec2 vUv;

		void main() {

			vec4 tex = texture2D( tDiffuse, vUv );

			gl_FragColor = sRGBTransferOETF( tex );

		}
