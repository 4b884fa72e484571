// source: three@0.187.0 src/renderers/shaders/ShaderLib/vsm.glsl.js (fragment)
// license: MIT
// verbatim: lines 15-57
// ShaderMaterial (vsm): variance shadow map blur pass, horizontal, VSM_SAMPLES 8 as WebGLShadowMap sets it (vsm ShaderLib).
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
// light counts substituted and #pragma unroll_loop loops unrolled as WebGLProgram does (replaceLightNums, unrollLoops)
// material configuration (WebGLProgram defines): VSM_SAMPLES 8, HORIZONTAL_PASS 1; sRGB output
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION
#define SHADER_TYPE ShaderMaterial
#define VSM_SAMPLES 8
#define HORIZONTAL_PASS 1

uniform sampler2D shadow_pass;
uniform vec2 resolution;
uniform float radius;

void main() {

	const float samples = float( VSM_SAMPLES );

	float mean = 0.0;
	float squared_mean = 0.0;

	float uvStride = samples <= 1.0 ? 0.0 : 2.0 / ( samples - 1.0 );
	float uvStart = samples <= 1.0 ? 0.0 : - 1.0;
	for ( float i = 0.0; i < samples; i ++ ) {

		float uvOffset = uvStart + i * uvStride;

		#ifdef HORIZONTAL_PASS

			vec2 distribution = texture2D( shadow_pass, ( gl_FragCoord.xy + vec2( uvOffset, 0.0 ) * radius ) / resolution ).rg;
			mean += distribution.x;
			squared_mean += distribution.y * distribution.y + distribution.x * distribution.x;

		#else

			float depth = texture2D( shadow_pass, ( gl_FragCoord.xy + vec2( 0.0, uvOffset ) * radius ) / resolution ).r;
			mean += depth;
			squared_mean += depth * depth;

		#endif

	}

	mean = mean / samples;
	squared_mean = squared_mean / samples;

	float std_dev = sqrt( max( 0.0, squared_mean - mean * mean ) );

	gl_FragColor = vec4( mean, std_dev, 0.0, 1.0 );

}
