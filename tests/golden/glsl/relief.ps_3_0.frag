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
    float l30_size = 0.0;
    float l31_i = 0.0;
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
        float v26 = ((-v25) >= 0.0 ? v21 : v17);  // %26:1 = cmp -%25, %21, %17
        l12_bestDepth = v26;  // store local=$bestDepth.12, %26
        // continuing
        float v27 = l13_i;  // %27:1 = load local=$i.13
        float v28 = v27 + 1.0;  // %28:1 = add %27, 1.0
        l13_i = v28;  // store local=$i.13, %28
    }
    float v29 = l12_bestDepth;  // %29:1 = load local=$bestDepth.12
    l11_depth = v29;  // store local=$depth.11, %29
    l30_size = 0.0625;  // store local=$size.30, 0.0625
    l31_i = 0.0;  // store local=$i.31, 0.0
    for (;;) {  // loop trips=6 max=6
        float v32 = l31_i;  // %32:1 = load local=$i.31
        float v33 = float(v32 >= 6.0);  // %33:1 = sge %32, 6.0
        if (v33 != 0.0) {
            break;
        }
        float v34 = l30_size;  // %34:1 = load local=$size.30
        float v35 = v34 * 0.5;  // %35:1 = mul %34, 0.5
        l30_size = v35;  // store local=$size.30, %35
        float v36 = l11_depth;  // %36:1 = load local=$depth.11
        vec2 v37 = (-v10) * vec2(v36) + v3;  // %37:2 = mad -%10, %36.xx, %3
        vec4 v38 = texture(normalBumpMap, v37);  // %38:4 = texld dim=2d, sampler=normalBumpMap, %37
        float v39 = 1.0 + (-v38.w);  // %39:1 = add 1.0, -%38.w
        float v40 = l12_bestDepth;  // %40:1 = load local=$bestDepth.12
        float v41 = v36 + (-v34);  // %41:1 = add %36, -%34
        float v42 = v36 + (-v39);  // %42:1 = add %36, -%39
        float v43 = (v42 >= 0.0 ? v41 : v36);  // %43:1 = cmp %42, %41, %36
        l11_depth = v43;  // store local=$depth.11, %43
        float v44 = (v42 >= 0.0 ? v36 : v40);  // %44:1 = cmp %42, %36, %40
        l12_bestDepth = v44;  // store local=$bestDepth.12, %44
        float v45 = v43 + v35;  // %45:1 = add %43, %35
        l11_depth = v45;  // store local=$depth.11, %45
        // continuing
        float v46 = l31_i;  // %46:1 = load local=$i.31
        float v47 = v46 + 1.0;  // %47:1 = add %46, 1.0
        l31_i = v47;  // store local=$i.31, %47
    }
    float v48 = l12_bestDepth;  // %48:1 = load local=$bestDepth.12
    vec2 v49 = (-v10) * vec2(v48) + v3;  // %49:2 = mad -%10, %48.xx, %3
    vec4 v50 = texture(normalBumpMap, v49);  // %50:4 = texld dim=2d, sampler=normalBumpMap, %49
    vec3 v51 = v50.xyz * vec3(2.0) + vec3(-1.0);  // %51:3 = mad %50.xyz, (2.0, 2.0, 2.0), -1.0
    vec3 v52 = v51 * min(1.0 / sqrt(dot(v51, v51)), 3.4028235e+38);  // %52:3 = nrm %51
    vec4 v53 = texture(colorMap, v49);  // %53:4 = texld dim=2d, sampler=colorMap, %49
    vec3 v54 = v4 * min(1.0 / sqrt(dot(v4, v4)), 3.4028235e+38);  // %54:3 = nrm %4
    float v55 = dot(v52, v54);  // %55:1 = dp3 %52, %54
    float v56 = max(v55, 0.0);  // %56:1 = max %55, 0.0
    vec3 v57 = v6 * vec3(v56) + vec3(v5);  // %57:3 = mad %6, %56.xxx, %5
    vec3 v58 = v53.xyz * v57;  // %58:3 = mul %53.xyz, %57
    vec4 v59 = vec4(v58, v53.w);  // %59:4 = vec %58, %53.w
    o_color0 = v59;  // output target=color0, %59
}
