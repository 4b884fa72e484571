ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// worldUnitsPerUV c3
// nearPlane c4
// farPlane c5
// normalBumpMap s0
// colorMap s1
def c6, 0, 1, 0.6666717529296875, 3
def c7, -1, 2, -2, -3
def c8, -0.6666717529296875, -0.3333396911621094, 0.3333396911621094, 7.62939453125e-06
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl t3.x
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r0.w, r0.z, c6.w
rcp r0.w, r0.w
mul r1.xy, r1, r0.w
add r1.z, t0.x, -r1.x
add r1.w, t0.y, -r1.y
mad r2.xy, r1, c7.z, t0
mad r1.xy, r1, c7.w, t0
texld r3, t0, s0
mov r5.x, r1.z
mov r5.y, r1.w
texld r4, r5, s0
texld r5, r2, s0
texld r6, r1, s0
add r0.w, r3.w, c7.x
cmp r1.z, r0.w, t0.x, r1.z
cmp r1.w, r0.w, t0.y, r1.w
add r2.z, r4.w, c8.x
cmp r2.z, r2.z, c6.x, c6.y
cmp r2.z, r0.w, c6.x, r2.z
cmp r1.z, -r2.z, r1.z, r2.x
cmp r1.w, -r2.z, r1.w, r2.y
add r2.x, r5.w, c8.y
cmp r2.x, r2.x, c6.x, r2.z
cmp r2.y, -r2.x, r1.z, r1.x
cmp r2.w, -r2.x, r1.w, r1.y
mov r7.x, r2.y
mov r7.y, r2.w
texld r1, r7, s1
cmp r2.y, r0.w, c6.y, c6.z
cmp r3, r0.w, r3, r4
cmp r0.w, -r2.z, r2.y, c8.z
cmp r3, -r2.z, r3, r5
cmp r0.w, -r2.x, r0.w, c8.w
cmp r2.xyz, -r2.x, r3, r6
add r0.w, c6.y, -r0.w
mul r0.w, r0.w, c0.x
mul r0.w, r0.w, c3.x
rcp r2.w, r0.z
mul r2.w, r0.w, r2.w
dp3 r0.x, t1, t1
rsq r0.x, r0.x
rcp r0.x, r0.x
rcp r0.x, r0.x
mad r2.w, r2.w, r0.x, c6.y
mul r2.w, t3.x, r2.w
mov r3.x, c4.x
add r0.x, c5.x, -r3.x
rcp r0.y, r0.x
mov r3.z, c4.x
mul r0.z, c5.x, r3.z
mul r2.w, r0.x, r2.w
rcp r2.w, r2.w
mul r2.w, r0.z, r2.w
mad r2.w, c5.x, r0.y, -r2.w
mov oDepth, r2.w
mad r0.xyz, r2, c7.y, c7.x
nrm r2.xyz, r0
nrm r0.xyz, t2
dp3 r0.x, r2, r0
max r0.x, r0.x, c6.x
mov r2.x, c2.x
mad r0.xyz, c1, r0.x, r2.x
mul r0.xyz, r1, r0
mov r0.w, r1.w
mov oC0, r0
// smcheck: 64 slots (5 texture, 59 arithmetic)
// emit_asm: 9 legalisation slots not in that count (4 swizzle split, 4 texld coordinate, 1 vec of a computed value)

