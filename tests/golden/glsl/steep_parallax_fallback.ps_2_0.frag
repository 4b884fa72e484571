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
    vec2 v10 = v8 * vec2(-2.0) + v3;  // %10:2 = mad %8, -2.0, %3
    vec2 v11 = v8 * vec2(-3.0) + v3;  // %11:2 = mad %8, -3.0, %3
    vec2 v12 = v8 * vec2(-4.0) + v3;  // %12:2 = mad %8, -4.0, %3
    vec2 v13 = v8 * vec2(-5.0) + v3;  // %13:2 = mad %8, -5.0, %3
    vec2 v14 = v8 * vec2(-6.0) + v3;  // %14:2 = mad %8, -6.0, %3
    vec2 v15 = v8 * vec2(-7.0) + v3;  // %15:2 = mad %8, -7.0, %3
    vec2 v16 = v8 * vec2(-8.0) + v3;  // %16:2 = mad %8, -8.0, %3
    vec2 v17 = v8 * vec2(-9.0) + v3;  // %17:2 = mad %8, -9.0, %3
    vec4 v18 = texture(normalBumpMap, v3);  // %18:4 = texld dim=2d, sampler=normalBumpMap, %3
    vec4 v19 = texture(normalBumpMap, v9);  // %19:4 = texld dim=2d, sampler=normalBumpMap, %9
    vec4 v20 = texture(normalBumpMap, v10);  // %20:4 = texld dim=2d, sampler=normalBumpMap, %10
    vec4 v21 = texture(normalBumpMap, v11);  // %21:4 = texld dim=2d, sampler=normalBumpMap, %11
    vec4 v22 = texture(normalBumpMap, v12);  // %22:4 = texld dim=2d, sampler=normalBumpMap, %12
    vec4 v23 = texture(normalBumpMap, v13);  // %23:4 = texld dim=2d, sampler=normalBumpMap, %13
    vec4 v24 = texture(normalBumpMap, v14);  // %24:4 = texld dim=2d, sampler=normalBumpMap, %14
    vec4 v25 = texture(normalBumpMap, v15);  // %25:4 = texld dim=2d, sampler=normalBumpMap, %15
    vec4 v26 = texture(normalBumpMap, v16);  // %26:4 = texld dim=2d, sampler=normalBumpMap, %16
    vec4 v27 = texture(normalBumpMap, v17);  // %27:4 = texld dim=2d, sampler=normalBumpMap, %17
    vec3 v28 = tsL;  // %28:3 = input name=tsL
    float v29 = ambient;  // %29:1 = uniform name=ambient, register=0
    vec3 v30 = lightColor;  // %30:3 = uniform name=lightColor, register=0
    float v31 = v18.w + (-1.0);  // %31:1 = add %18.w, -1.0
    float v32 = (v31 >= 0.0 ? 0.0 : 1.0);  // %32:1 = cmp %31, 0.0, 1.0
    vec2 v33 = (-v8) * vec2(v32) + v3;  // %33:2 = mad -%8, %32.xx, %3
    float v34 = v19.w + (-0.90908813);  // %34:1 = add %19.w, -0.909088134765625
    float v35 = (v34 >= 0.0 ? 0.0 : v32);  // %35:1 = cmp %34, 0.0, %32
    vec2 v36 = (-v8) * vec2(v35) + v33;  // %36:2 = mad -%8, %35.xx, %33
    float v37 = v20.w + (-0.81817627);  // %37:1 = add %20.w, -0.81817626953125
    float v38 = (v37 >= 0.0 ? 0.0 : v35);  // %38:1 = cmp %37, 0.0, %35
    vec2 v39 = (-v8) * vec2(v38) + v36;  // %39:2 = mad -%8, %38.xx, %36
    float v40 = v21.w + (-0.7272644);  // %40:1 = add %21.w, -0.727264404296875
    float v41 = (v40 >= 0.0 ? 0.0 : v38);  // %41:1 = cmp %40, 0.0, %38
    vec2 v42 = (-v8) * vec2(v41) + v39;  // %42:2 = mad -%8, %41.xx, %39
    float v43 = v22.w + (-0.63635254);  // %43:1 = add %22.w, -0.6363525390625
    float v44 = (v43 >= 0.0 ? 0.0 : v41);  // %44:1 = cmp %43, 0.0, %41
    vec2 v45 = (-v8) * vec2(v44) + v42;  // %45:2 = mad -%8, %44.xx, %42
    float v46 = v23.w + (-0.5454407);  // %46:1 = add %23.w, -0.545440673828125
    float v47 = (v46 >= 0.0 ? 0.0 : v44);  // %47:1 = cmp %46, 0.0, %44
    vec2 v48 = (-v8) * vec2(v47) + v45;  // %48:2 = mad -%8, %47.xx, %45
    float v49 = v24.w + (-0.45453262);  // %49:1 = add %24.w, -0.4545326232910156
    float v50 = (v49 >= 0.0 ? 0.0 : v47);  // %50:1 = cmp %49, 0.0, %47
    vec2 v51 = (-v8) * vec2(v50) + v48;  // %51:2 = mad -%8, %50.xx, %48
    float v52 = v25.w + (-0.36362457);  // %52:1 = add %25.w, -0.36362457275390625
    float v53 = (v52 >= 0.0 ? 0.0 : v50);  // %53:1 = cmp %52, 0.0, %50
    vec2 v54 = (-v8) * vec2(v53) + v51;  // %54:2 = mad -%8, %53.xx, %51
    float v55 = v26.w + (-0.27271652);  // %55:1 = add %26.w, -0.2727165222167969
    float v56 = (v55 >= 0.0 ? 0.0 : v53);  // %56:1 = cmp %55, 0.0, %53
    vec2 v57 = (-v8) * vec2(v56) + v54;  // %57:2 = mad -%8, %56.xx, %54
    float v58 = v27.w + (-0.18180847);  // %58:1 = add %27.w, -0.1818084716796875
    float v59 = (v58 >= 0.0 ? 0.0 : v56);  // %59:1 = cmp %58, 0.0, %56
    vec2 v60 = v8 * vec2(-1e+01) + v3;  // %60:2 = mad %8, -10.0, %3
    vec2 v61 = (-v8) * vec2(v59) + v57;  // %61:2 = mad -%8, %59.xx, %57
    vec4 v62 = texture(normalBumpMap, v60);  // %62:4 = texld dim=2d, sampler=normalBumpMap, %60
    float v63 = v62.w + (-0.09089947);  // %63:1 = add %62.w, -0.09089946746826172
    float v64 = (v63 >= 0.0 ? 0.0 : v59);  // %64:1 = cmp %63, 0.0, %59
    vec2 v65 = (-v8) * vec2(v64) + v61;  // %65:2 = mad -%8, %64.xx, %61
    vec4 v66 = texture(normalBumpMap, v65);  // %66:4 = texld dim=2d, sampler=normalBumpMap, %65
    vec3 v67 = v66.xyz * vec3(2.0) + vec3(-1.0);  // %67:3 = mad %66.xyz, (2.0, 2.0, 2.0), -1.0
    vec3 v68 = v67 * min(1.0 / sqrt(dot(v67, v67)), 3.4028235e+38);  // %68:3 = nrm %67
    vec4 v69 = texture(colorMap, v65);  // %69:4 = texld dim=2d, sampler=colorMap, %65
    vec3 v70 = v28 * min(1.0 / sqrt(dot(v28, v28)), 3.4028235e+38);  // %70:3 = nrm %28
    float v71 = dot(v68, v70);  // %71:1 = dp3 %68, %70
    float v72 = max(v71, 0.0);  // %72:1 = max %71, 0.0
    vec3 v73 = v30 * vec3(v72) + vec3(v29);  // %73:3 = mad %30, %72.xxx, %29
    vec3 v74 = v69.xyz * v73;  // %74:3 = mul %69.xyz, %73
    vec4 v75 = vec4(v74, v69.w);  // %75:4 = vec %74, %69.w
    o_color0 = v75;  // output target=color0, %75
}
