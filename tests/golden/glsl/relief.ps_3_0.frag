#version 330
// smcheck: shaders/ps30/relief.frag after the ps_3_0 passes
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
    float l11_depth = 0.0;
    float l12_bestDepth = 0.0;
    float l13_i = 0.0;
    float l31_size = 0.0;
    float l32_i = 0.0;
    o_color0 = vec4(0.0);
    vec3 v1 = tsE;  // %1:3 = input name=tsE
    float v2 = bumpScale;  // %2:1 = uniform name=bumpScale, register=0
    vec2 v3 = texCoord;  // %3:2 = input name=texCoord
    vec3 v4 = tsL;  // %4:3 = input name=tsL
    float v5 = ambient;  // %5:1 = uniform name=ambient, register=0
    vec3 v6 = lightColor;  // %6:3 = uniform name=lightColor, register=0
    vec3 v7 = v1 * min(1.0 / sqrt(dot(v1, v1)), 3.4028235e+38);  // %7:3 = nrm %1
    vec2 v8 = v7.xy * vec2(v2);  // %8:2 = mul %7.xy, %2
    float v9 = 1.0 / v7.z;  // %9:1 = rcp %7.z
    vec2 v10 = v8 * vec2(v9);  // %10:2 = mul %8, %9
    l11_depth = 0.0;  // store local=$depth.11, 0.0
    l12_bestDepth = 1.0;  // store local=$bestDepth.12, 1.0
    l13_i = 0.0;  // store local=$i.13, 0.0
    for (;;) {  // loop trips=15 max=15
        float v14 = l13_i;  // %14:1 = load local=$i.13
        float v15 = float(v14 >= 15.0);  // %15:1 = sge %14, 15.0
        if (v15 != 0.0) {
            break;
        }
        float v16 = l11_depth;  // %16:1 = load local=$depth.11
        float v17 = v16 + 0.0625;  // %17:1 = add %16, 0.0625
        l11_depth = v17;  // store local=$depth.11, %17
        vec2 v18 = (-v10) * vec2(v17) + v3;  // %18:2 = mad -%10, %17.xx, %3
        vec4 v19 = texture(normalBumpMap, v18);  // %19:4 = texld dim=2d, sampler=normalBumpMap, %18
        float v20 = 1.0 + (-v19.w);  // %20:1 = add 1.0, -%19.w
        float v21 = l12_bestDepth;  // %21:1 = load local=$bestDepth.12
        float v22 = 0.996 + (-v21);  // %22:1 = add 0.996, -%21
        float v23 = v17 + (-v20);  // %23:1 = add %17, -%20
        float v24 = (v23 >= 0.0 ? 1.0 : 0.0);  // %24:1 = cmp %23, 1.0, 0.0
        float v25 = (v22 >= 0.0 ? 0.0 : v24);  // %25:1 = cmp %22, 0.0, %24
        float v26 = l12_bestDepth;  // %26:1 = load local=$bestDepth.12
        float v27 = ((-v25) >= 0.0 ? v26 : v17);  // %27:1 = cmp -%25, %26, %17
        l12_bestDepth = v27;  // store local=$bestDepth.12, %27
        // continuing
        float v28 = l13_i;  // %28:1 = load local=$i.13
        float v29 = v28 + 1.0;  // %29:1 = add %28, 1.0
        l13_i = v29;  // store local=$i.13, %29
    }
    float v30 = l12_bestDepth;  // %30:1 = load local=$bestDepth.12
    l11_depth = v30;  // store local=$depth.11, %30
    l31_size = 0.0625;  // store local=$size.31, 0.0625
    l32_i = 0.0;  // store local=$i.32, 0.0
    for (;;) {  // loop trips=6 max=6
        float v33 = l32_i;  // %33:1 = load local=$i.32
        float v34 = float(v33 >= 6.0);  // %34:1 = sge %33, 6.0
        if (v34 != 0.0) {
            break;
        }
        float v35 = l31_size;  // %35:1 = load local=$size.31
        float v36 = v35 * 0.5;  // %36:1 = mul %35, 0.5
        l31_size = v36;  // store local=$size.31, %36
        float v37 = l11_depth;  // %37:1 = load local=$depth.11
        vec2 v38 = (-v10) * vec2(v37) + v3;  // %38:2 = mad -%10, %37.xx, %3
        vec4 v39 = texture(normalBumpMap, v38);  // %39:4 = texld dim=2d, sampler=normalBumpMap, %38
        float v40 = 1.0 + (-v39.w);  // %40:1 = add 1.0, -%39.w
        float v41 = l11_depth;  // %41:1 = load local=$depth.11
        float v42 = l11_depth;  // %42:1 = load local=$depth.11
        float v43 = l12_bestDepth;  // %43:1 = load local=$bestDepth.12
        float v44 = v41 + (-v40);  // %44:1 = add %41, -%40
        float v45 = (v44 >= 0.0 ? v42 : v43);  // %45:1 = cmp %44, %42, %43
        l12_bestDepth = v45;  // store local=$bestDepth.12, %45
        float v46 = l11_depth;  // %46:1 = load local=$depth.11
        float v47 = v46 + (-v35);  // %47:1 = add %46, -%35
        float v48 = l11_depth;  // %48:1 = load local=$depth.11
        float v49 = (v44 >= 0.0 ? v47 : v48);  // %49:1 = cmp %44, %47, %48
        l11_depth = v49;  // store local=$depth.11, %49
        float v50 = v49 + v36;  // %50:1 = add %49, %36
        l11_depth = v50;  // store local=$depth.11, %50
        // continuing
        float v51 = l32_i;  // %51:1 = load local=$i.32
        float v52 = v51 + 1.0;  // %52:1 = add %51, 1.0
        l32_i = v52;  // store local=$i.32, %52
    }
    float v53 = l12_bestDepth;  // %53:1 = load local=$bestDepth.12
    vec2 v54 = (-v10) * vec2(v53) + v3;  // %54:2 = mad -%10, %53.xx, %3
    vec4 v55 = texture(normalBumpMap, v54);  // %55:4 = texld dim=2d, sampler=normalBumpMap, %54
    vec3 v56 = v55.xyz * vec3(2.0) + vec3(-1.0);  // %56:3 = mad %55.xyz, (2.0, 2.0, 2.0), -1.0
    vec3 v57 = v56 * min(1.0 / sqrt(dot(v56, v56)), 3.4028235e+38);  // %57:3 = nrm %56
    vec4 v58 = texture(colorMap, v54);  // %58:4 = texld dim=2d, sampler=colorMap, %54
    vec3 v59 = v4 * min(1.0 / sqrt(dot(v4, v4)), 3.4028235e+38);  // %59:3 = nrm %4
    float v60 = dot(v57, v59);  // %60:1 = dp3 %57, %59
    float v61 = max(v60, 0.0);  // %61:1 = max %60, 0.0
    vec3 v62 = v6 * vec3(v61) + vec3(v5);  // %62:3 = mad %6, %61.xxx, %5
    vec3 v63 = v58.xyz * v62;  // %63:3 = mul %58.xyz, %62
    vec4 v64 = vec4(v63, v58.w);  // %64:4 = vec %63, %58.w
    o_color0 = v64;  // output target=color0, %64
}
