// source: three@0.187.0 examples/jsm/objects/Lensflare.js (fragmentShader template at line 447)
// license: MIT
// verbatim: lines 10-27
// Lensflare element: textured flare with occlusion-map visibility.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		precision highp float;

		uniform sampler2D map;
		uniform vec3 color;

		varying vec2 vUV;
		varying float vVisibility;

		void main() {

			vec4 texture = texture2D( map, vUV );
			texture.a *= vVisibility;
			gl_FragColor = texture;
			gl_FragColor.rgb *= color;

		}
