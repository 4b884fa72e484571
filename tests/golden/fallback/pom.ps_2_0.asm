ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0.6666717529296875, 1, 0, 0.3333320617675781
def c4, -1, 2, -2, -3
def c5, -0.6666717529296875, 0.3333396911621094, -0.3333396911621094, 7.62939453125e-06
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
rcp r1.z, r0.z
mul r0.xy, r1, r1.z
mul r0.xy, r0, c3.w
add r0.z, t0.x, -r0.x
add r0.w, t0.y, -r0.y
mad r1.xy, r0, c4.z, t0
mad r1.z, r0.x, c4.w, t0.x
mad r1.w, r0.y, c4.w, t0.y
texld r2, t0, s0
mov r4.x, r0.z
mov r4.y, r0.w
texld r3, r4, s0
texld r4, r1, s0
mov r2.x, r1.z
mov r2.y, r1.w
texld r5, r2, s0
add r2.x, r2.w, c4.x
cmp r2.y, r2.x, c3.y, c3.x
cmp r2.z, r2.x, c3.y, c3.y
cmp r3.x, r2.x, r2.w, r3.w
cmp r0.z, r2.x, t0.x, r0.z
cmp r0.w, r2.x, t0.y, r0.w
add r3.y, r3.w, c5.x
cmp r3.y, r3.y, c3.z, c3.y
cmp r2.x, r2.x, c3.z, r3.y
cmp r2.y, -r2.x, r2.y, c5.y
cmp r2.z, -r2.x, r2.z, c3.x
cmp r3.x, -r2.x, r3.x, r4.w
cmp r2.w, -r2.x, r2.w, r3.w
cmp r0.z, -r2.x, r0.z, r1.x
cmp r0.w, -r2.x, r0.w, r1.y
add r1.x, r4.w, c5.z
cmp r2.x, r1.x, c3.z, r2.x
cmp r2.y, -r2.x, r2.y, c5.w
cmp r2.z, -r2.x, r2.z, c5.y
cmp r1.x, -r2.x, r3.x, r5.w
cmp r1.y, -r2.x, r2.w, r4.w
cmp r0.zw, -r2.x, r0, r1
add r1.y, r2.z, -r1.y
add r1.x, r2.y, -r1.x
add r1.x, r1.y, -r1.x
rcp r1.z, r1.x
mul r1.y, r1.y, r1.z
mul r1.x, r1.x, r1.x
cmp r1.x, -r1.x, c3.z, r1.y
add r1.x, c3.y, -r1.x
mad r0.x, r0.x, r1.x, r0.z
mad r0.y, r0.y, r1.x, r0.w
texld r1, r0, s0
texld r0, r0, s1
mad r1.xyz, r1, c4.y, c4.x
nrm r2.xyz, r1
nrm r1.xyz, t2
dp3 r1.x, r2, r1
max r1.x, r1.x, c3.z
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 58 slots (6 texture, 52 arithmetic)
// emit_asm: 10 legalisation slots not in that count (5 swizzle split, 4 texld coordinate, 1 vec of a computed value)

