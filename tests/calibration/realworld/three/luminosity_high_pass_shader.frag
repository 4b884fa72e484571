// source: three@0.187.0 examples/jsm/shaders/LuminosityHighPassShader.js (LuminosityHighPassShader.fragmentShader)
// license: MIT
// verbatim: lines 14-36
// LuminosityHighPassShader.fragmentShader: luminosity high-pass (bloom threshold with smoothstep).
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION
float luminance( const in vec3 rgb ) {
	const vec3 weights = vec3( 0.2126, 0.7152, 0.0722 );
	return dot( weights, rgb );
}


		uniform sampler2D tDiffuse;
		uniform vec3 defaultColor;
		uniform float defaultOpacity;
		uniform float luminosityThreshold;
		uniform float smoothWidth;

		varying vec2 vUv;

		void main() {

			vec4 texel = texture2D( tDiffuse, vUv );

			float v = luminance( texel.xyz );

			vec4 outputColor = vec4( defaultColor.rgb, defaultOpacity );

			float alpha = smoothstep( luminosityThreshold, luminosityThreshold + smoothWidth, v );

			gl_FragColor = mix( outputColor, texel, alpha );

		}
