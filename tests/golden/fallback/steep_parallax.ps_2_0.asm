ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 7, -0.857147216796875, -0.71429443359375, -0.571441650390625
def c5, -0.4285850524902344, -0.28572845458984375, -0.14287185668945312, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mad r0.xy, -r1, r1.z, t0
mad r0.z, -r1.x, r1.z, r0.x
mad r0.w, -r1.y, r1.z, r0.y
mad r2.x, -r1.x, r1.z, r0.z
mad r2.y, -r1.y, r1.z, r0.w
mad r2.z, -r1.x, r1.z, r2.x
mad r2.w, -r1.y, r1.z, r2.y
texld r3, t0, s0
texld r4, r0, s0
mov r6.x, r0.z
mov r6.y, r0.w
texld r5, r6, s0
texld r6, r2, s0
mov r8.x, r2.z
mov r8.y, r2.w
texld r7, r8, s0
add r1.w, r3.w, c3.z
cmp r0.xy, r1.w, t0, r0
cmp r3, r1.w, r3, r4
add r4.x, r4.w, c4.y
cmp r4.x, r4.x, c3.x, c3.y
cmp r1.w, r1.w, c3.x, r4.x
cmp r0.x, -r1.w, r0.x, r0.z
cmp r0.y, -r1.w, r0.y, r0.w
cmp r3, -r1.w, r3, r5
add r0.z, r5.w, c4.z
cmp r1.w, r0.z, c3.x, r1.w
cmp r2.xy, -r1.w, r0, r2
cmp r0, -r1.w, r3, r6
add r3.x, r6.w, c4.w
cmp r1.w, r3.x, c3.x, r1.w
cmp r2.x, -r1.w, r2.x, r2.z
cmp r2.y, -r1.w, r2.y, r2.w
cmp r0, -r1.w, r0, r7
add r3.x, r7.w, c5.x
cmp r1.w, r3.x, c3.x, r1.w
mad r2.z, -r1.x, r1.z, r2.z
mad r2.w, -r1.y, r1.z, r2.w
mov r4.x, r2.z
mov r4.y, r2.w
texld r3, r4, s0
cmp r2.x, -r1.w, r2.x, r2.z
cmp r2.y, -r1.w, r2.y, r2.w
cmp r0, -r1.w, r0, r3
add r3.x, r3.w, c5.y
cmp r1.w, r3.x, c3.x, r1.w
mad r2.z, -r1.x, r1.z, r2.z
mad r2.w, -r1.y, r1.z, r2.w
mov r4.x, r2.z
mov r4.y, r2.w
texld r3, r4, s0
cmp r2.x, -r1.w, r2.x, r2.z
cmp r2.y, -r1.w, r2.y, r2.w
cmp r0, -r1.w, r0, r3
add r3.x, r3.w, c5.z
cmp r1.w, r3.x, c3.x, r1.w
mad r2.z, -r1.x, r1.z, r2.z
mad r2.w, -r1.y, r1.z, r2.w
mov r1.x, r2.z
mov r1.y, r2.w
texld r3, r1, s0
cmp r1.x, -r1.w, r2.x, r2.z
cmp r1.y, -r1.w, r2.y, r2.w
cmp r0.xyz, -r1.w, r0, r3
mad r0.xyz, r0, c3.w, c3.z
nrm r2.xyz, r0
texld r0, r1, s1
nrm r1.xyz, t2
dp3 r1.x, r2, r1
max r1.x, r1.x, c3.x
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 63 slots (9 texture, 54 arithmetic)
// emit_asm: 22 legalisation slots not in that count (11 swizzle split, 10 texld coordinate, 1 vec of a computed value)

