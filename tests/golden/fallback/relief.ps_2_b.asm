ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0.0625, 1, -0.0040000000000000036, 0.9335
def c4, 0, -1, 2, 0.125
def c5, 0.1875, 0.25, 0.3125, 0.375
def c6, 0.4375, 0.5, 0.5625, 0.625
def c7, 0.6875, 0.75, 0.8125, 0.875
def c8, 0.9375, 0.996, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
rcp r1.z, r0.z
mul r0.xy, r1, r1.z
mad r0.z, -r0.x, c3.x, t0.x
mad r0.w, -r0.y, c3.x, t0.y
mad r1.xy, -r0, c4.w, t0
mad r1.z, -r0.x, c5.x, t0.x
mad r1.w, -r0.y, c5.x, t0.y
mad r2.xy, -r0, c5.y, t0
mad r2.z, -r0.x, c5.z, t0.x
mad r2.w, -r0.y, c5.z, t0.y
mad r3.xy, -r0, c5.w, t0
mad r3.z, -r0.x, c6.x, t0.x
mad r3.w, -r0.y, c6.x, t0.y
mad r4.xy, -r0, c6.y, t0
mad r4.z, -r0.x, c6.z, t0.x
mad r4.w, -r0.y, c6.z, t0.y
mad r5.xy, -r0, c6.w, t0
mad r5.z, -r0.x, c7.x, t0.x
mad r5.w, -r0.y, c7.x, t0.y
mad r6.xy, -r0, c7.y, t0
mad r6.z, -r0.x, c7.z, t0.x
mad r6.w, -r0.y, c7.z, t0.y
mad r7.xy, -r0, c7.w, t0
mad r7.z, -r0.x, c8.x, t0.x
mad r7.w, -r0.y, c8.x, t0.y
mov r9.x, r0.z
mov r9.y, r0.w
texld r8, r9, s0
texld r9, r1, s0
mov r8.x, r1.z
mov r8.y, r1.w
texld r1, r8, s0
texld r10, r2, s0
mov r1.x, r2.z
mov r1.y, r2.w
texld r2, r1, s0
texld r11, r3, s0
mov r1.x, r3.z
mov r1.y, r3.w
texld r3, r1, s0
texld r12, r4, s0
mov r1.x, r4.z
mov r1.y, r4.w
texld r4, r1, s0
texld r13, r5, s0
mov r1.x, r5.z
mov r1.y, r5.w
texld r5, r1, s0
texld r14, r6, s0
mov r1.x, r6.z
mov r1.y, r6.w
texld r6, r1, s0
texld r15, r7, s0
mov r1.x, r7.z
mov r1.y, r7.w
texld r7, r1, s0
add r0.z, c3.y, -r8.w
add r0.z, c3.x, -r0.z
cmp r0.w, r0.z, c3.x, c3.y
add r1.x, c3.y, -r9.w
cmp r0.z, r0.z, c3.w, c3.z
add r1.x, c4.w, -r1.x
mov r2.x, c4.x
cmp r1.x, r1.x, c3.y, r2.x
cmp r0.z, r0.z, c4.x, r1.x
cmp r0.z, -r0.z, r0.w, c4.w
add r0.w, c3.y, -r1.w
add r2.x, c8.y, -r0.z
add r0.w, c5.x, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r2.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.x
add r0.w, c3.y, -r10.w
add r2.x, c8.y, -r0.z
add r0.w, c5.y, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r2.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.y
add r0.w, c3.y, -r2.w
add r3.x, c8.y, -r0.z
add r0.w, c5.z, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r3.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.z
add r0.w, c3.y, -r11.w
add r3.x, c8.y, -r0.z
add r0.w, c5.w, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r3.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.w
add r0.w, c3.y, -r3.w
add r4.x, c8.y, -r0.z
add r0.w, c6.x, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r4.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c6.x
add r0.w, c3.y, -r12.w
add r4.x, c8.y, -r0.z
add r0.w, c6.y, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r4.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c6.y
add r0.w, c3.y, -r4.w
add r5.x, c8.y, -r0.z
add r0.w, c6.z, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r5.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c6.z
add r0.w, c3.y, -r13.w
add r5.x, c8.y, -r0.z
add r0.w, c6.w, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r5.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c6.w
add r0.w, c3.y, -r5.w
add r6.x, c8.y, -r0.z
add r0.w, c7.x, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r6.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c7.x
add r0.w, c3.y, -r14.w
add r6.x, c8.y, -r0.z
add r0.w, c7.y, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r6.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c7.y
add r0.w, c3.y, -r6.w
add r7.x, c8.y, -r0.z
add r0.w, c7.z, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r7.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c7.z
add r0.w, c3.y, -r15.w
add r7.x, c8.y, -r0.z
add r0.w, c7.w, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r7.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c7.w
add r0.w, c3.y, -r7.w
add r1.x, c8.y, -r0.z
add r0.w, c8.x, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r1.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c8.x
mad r0.xy, -r0, r0.z, t0
texld r1, r0, s0
texld r0, r0, s1
mad r1.xyz, r1, c4.z, c4.y
nrm r2.xyz, r1
nrm r1.xyz, t2
dp3 r1.x, r2, r1
max r1.x, r1.x, c4.x
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 139 slots (17 texture, 122 arithmetic)
// emit_asm: 39 legalisation slots not in that count (14 constant port, 8 swizzle split, 16 texld coordinate, 1 vec of a computed value)

