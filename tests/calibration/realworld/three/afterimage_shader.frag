// source: three@0.187.0 examples/jsm/shaders/AfterimageShader.js (AfterimageShader.fragmentShader)
// license: MIT
// verbatim: lines 10-34
// AfterimageShader.fragmentShader: afterimage (motion trail) post-process: blend with the previous frame above a threshold.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float damp;

		uniform sampler2D tOld;
		uniform sampler2D tNew;

		varying vec2 vUv;

		vec4 when_gt( vec4 x, float y ) {

			return max( sign( x - y ), 0.0 );

		}

		void main() {

			vec4 texelOld = texture2D( tOld, vUv );
			vec4 texelNew = texture2D( tNew, vUv );

			texelOld *= damp * when_gt( texelOld, 0.1 );

			gl_FragColor = max(texelNew, texelOld);

		}
