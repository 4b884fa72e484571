// source: three@0.187.0 examples/jsm/shaders/ConvolutionShader.js (ConvolutionShader.fragmentShader)
// license: MIT
// verbatim: lines 12-35
// ConvolutionShader.fragmentShader: 1D convolution blur with a 25-tap uniform kernel (KERNEL_SIZE_INT 25).
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION
#define KERNEL_SIZE_FLOAT 25.0
#define KERNEL_SIZE_INT 25


		uniform float cKernel[ KERNEL_SIZE_INT ];

		uniform sampler2D tDiffuse;
		uniform vec2 uImageIncrement;

		varying vec2 vUv;

		void main() {

			vec2 imageCoord = vUv;
			vec4 sum = vec4( 0.0, 0.0, 0.0, 0.0 );

			for( int i = 0; i < KERNEL_SIZE_INT; i ++ ) {

				sum += texture2D( tDiffuse, imageCoord ) * cKernel[ i ];
				imageCoord += uImageIncrement;

			}

			gl_FragColor = sum;

		}
