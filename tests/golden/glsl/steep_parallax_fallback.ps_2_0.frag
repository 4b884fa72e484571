#version 330
// smcheck: shaders/ps20/steep_parallax_fallback.frag after the ps_2_0 passes
in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
layout(location = 0) out vec4 o_color0;

void main()
{
    o_color0 = vec4(0.0);
    vec3 v1 = tsE;  // %1:3 = input name=tsE
    float v2 = bumpScale;  // %2:1 = uniform name=bumpScale, register=0
    vec2 v3 = texCoord;  // %3:2 = input name=texCoord
    vec3 v4 = v1 * min(1.0 / sqrt(dot(v1, v1)), 3.4028235e+38);  // %4:3 = nrm %1
    vec2 v5 = v4.xy * vec2(v2);  // %5:2 = mul %4.xy, %2
    float v6 = v4.z * 11.0;  // %6:1 = mul %4.z, 11.0
    float v7 = 1.0 / v6;  // %7:1 = rcp %6
    vec2 v8 = v5 * vec2(v7);  // %8:2 = mul %5, %7
    vec2 v9 = v3 + (-v8);  // %9:2 = add %3, -%8
    vec2 v10 = v9 + (-v8);  // %10:2 = add %9, -%8
    vec2 v11 = v10 + (-v8);  // %11:2 = add %10, -%8
    vec2 v12 = v11 + (-v8);  // %12:2 = add %11, -%8
    vec2 v13 = v12 + (-v8);  // %13:2 = add %12, -%8
    vec2 v14 = v13 + (-v8);  // %14:2 = add %13, -%8
    vec2 v15 = v14 + (-v8);  // %15:2 = add %14, -%8
    vec2 v16 = v15 + (-v8);  // %16:2 = add %15, -%8
    vec4 v17 = texture(normalBumpMap, v3);  // %17:4 = texld dim=2d, sampler=normalBumpMap, %3
    vec4 v18 = texture(normalBumpMap, v9);  // %18:4 = texld dim=2d, sampler=normalBumpMap, %9
    vec4 v19 = texture(normalBumpMap, v10);  // %19:4 = texld dim=2d, sampler=normalBumpMap, %10
    vec4 v20 = texture(normalBumpMap, v11);  // %20:4 = texld dim=2d, sampler=normalBumpMap, %11
    vec4 v21 = texture(normalBumpMap, v12);  // %21:4 = texld dim=2d, sampler=normalBumpMap, %12
    vec4 v22 = texture(normalBumpMap, v13);  // %22:4 = texld dim=2d, sampler=normalBumpMap, %13
    vec4 v23 = texture(normalBumpMap, v14);  // %23:4 = texld dim=2d, sampler=normalBumpMap, %14
    vec4 v24 = texture(normalBumpMap, v15);  // %24:4 = texld dim=2d, sampler=normalBumpMap, %15
    vec4 v25 = texture(normalBumpMap, v16);  // %25:4 = texld dim=2d, sampler=normalBumpMap, %16
    vec3 v26 = tsL;  // %26:3 = input name=tsL
    float v27 = ambient;  // %27:1 = uniform name=ambient, register=0
    vec3 v28 = lightColor;  // %28:3 = uniform name=lightColor, register=0
    float v29 = v17.w + (-1.0);  // %29:1 = add %17.w, -1.0
    float v30 = (v29 >= 0.0 ? 0.0 : 1.0);  // %30:1 = cmp %29, 0.0, 1.0
    vec2 v31 = (-v8) * vec2(v30) + v3;  // %31:2 = mad -%8, %30.xx, %3
    float v32 = v18.w + (-0.90908813);  // %32:1 = add %18.w, -0.909088134765625
    float v33 = (v32 >= 0.0 ? 0.0 : v30);  // %33:1 = cmp %32, 0.0, %30
    vec2 v34 = (-v8) * vec2(v33) + v31;  // %34:2 = mad -%8, %33.xx, %31
    float v35 = v19.w + (-0.81817627);  // %35:1 = add %19.w, -0.81817626953125
    float v36 = (v35 >= 0.0 ? 0.0 : v33);  // %36:1 = cmp %35, 0.0, %33
    vec2 v37 = (-v8) * vec2(v36) + v34;  // %37:2 = mad -%8, %36.xx, %34
    float v38 = v20.w + (-0.7272644);  // %38:1 = add %20.w, -0.727264404296875
    float v39 = (v38 >= 0.0 ? 0.0 : v36);  // %39:1 = cmp %38, 0.0, %36
    vec2 v40 = (-v8) * vec2(v39) + v37;  // %40:2 = mad -%8, %39.xx, %37
    float v41 = v21.w + (-0.63635254);  // %41:1 = add %21.w, -0.6363525390625
    float v42 = (v41 >= 0.0 ? 0.0 : v39);  // %42:1 = cmp %41, 0.0, %39
    vec2 v43 = (-v8) * vec2(v42) + v40;  // %43:2 = mad -%8, %42.xx, %40
    float v44 = v22.w + (-0.5454407);  // %44:1 = add %22.w, -0.545440673828125
    float v45 = (v44 >= 0.0 ? 0.0 : v42);  // %45:1 = cmp %44, 0.0, %42
    vec2 v46 = (-v8) * vec2(v45) + v43;  // %46:2 = mad -%8, %45.xx, %43
    float v47 = v23.w + (-0.45453262);  // %47:1 = add %23.w, -0.4545326232910156
    float v48 = (v47 >= 0.0 ? 0.0 : v45);  // %48:1 = cmp %47, 0.0, %45
    vec2 v49 = (-v8) * vec2(v48) + v46;  // %49:2 = mad -%8, %48.xx, %46
    float v50 = v24.w + (-0.36362457);  // %50:1 = add %24.w, -0.36362457275390625
    float v51 = (v50 >= 0.0 ? 0.0 : v48);  // %51:1 = cmp %50, 0.0, %48
    vec2 v52 = (-v8) * vec2(v51) + v49;  // %52:2 = mad -%8, %51.xx, %49
    float v53 = v25.w + (-0.27271652);  // %53:1 = add %25.w, -0.2727165222167969
    float v54 = (v53 >= 0.0 ? 0.0 : v51);  // %54:1 = cmp %53, 0.0, %51
    vec2 v55 = v16 + (-v8);  // %55:2 = add %16, -%8
    vec2 v56 = (-v8) * vec2(v54) + v52;  // %56:2 = mad -%8, %54.xx, %52
    vec4 v57 = texture(normalBumpMap, v55);  // %57:4 = texld dim=2d, sampler=normalBumpMap, %55
    float v58 = v57.w + (-0.18180847);  // %58:1 = add %57.w, -0.1818084716796875
    float v59 = (v58 >= 0.0 ? 0.0 : v54);  // %59:1 = cmp %58, 0.0, %54
    vec2 v60 = v55 + (-v8);  // %60:2 = add %55, -%8
    vec2 v61 = (-v8) * vec2(v59) + v56;  // %61:2 = mad -%8, %59.xx, %56
    vec4 v62 = texture(normalBumpMap, v60);  // %62:4 = texld dim=2d, sampler=normalBumpMap, %60
    float v63 = v62.w + (-0.09089947);  // %63:1 = add %62.w, -0.09089946746826172
    float v64 = (v63 >= 0.0 ? 0.0 : v59);  // %64:1 = cmp %63, 0.0, %59
    vec2 v65 = (-v8) * vec2(v64) + v61;  // %65:2 = mad -%8, %64.xx, %61
    vec4 v66 = texture(normalBumpMap, v65);  // %66:4 = texld dim=2d, sampler=normalBumpMap, %65
    vec3 v67 = v66.xyz * vec3(2.0) + vec3(-1.0);  // %67:3 = mad %66.xyz, (2.0, 2.0, 2.0), -1.0
    vec3 v68 = v67 * min(1.0 / sqrt(dot(v67, v67)), 3.4028235e+38);  // %68:3 = nrm %67
    vec4 v69 = texture(colorMap, v65);  // %69:4 = texld dim=2d, sampler=colorMap, %65
    vec3 v70 = v26 * min(1.0 / sqrt(dot(v26, v26)), 3.4028235e+38);  // %70:3 = nrm %26
    float v71 = dot(v68, v70);  // %71:1 = dp3 %68, %70
    float v72 = max(v71, 0.0);  // %72:1 = max %71, 0.0
    vec3 v73 = v28 * vec3(v72) + vec3(v27);  // %73:3 = mad %28, %72.xxx, %27
    vec3 v74 = v69.xyz * v73;  // %74:3 = mul %69.xyz, %73
    vec4 v75 = vec4(v74, v69.w);  // %75:4 = vec %74, %69.w
    o_color0 = v75;  // output target=color0, %75
}
