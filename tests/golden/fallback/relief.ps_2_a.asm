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
def c8, 0.9375, 0.996, -0.0625, 0.03125
def c9, 0.015625, 0.0078125, 0.00390625, 0.001953125
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
mul r1.xy, r0.xy, c0.x
rcp r1.z, r0.z
mul r0.xy, r1.xy, r1.z
mad r0.zw, -r0.xxxy, c3.x, t0.xxxy
mad r1.xy, -r0.xy, c4.w, t0.xy
mad r1.zw, -r0.xxxy, c5.x, t0.xxxy
mad r2.xy, -r0.xy, c5.y, t0.xy
mad r2.zw, -r0.xxxy, c5.z, t0.xxxy
mad r3.xy, -r0.xy, c5.w, t0.xy
mad r3.zw, -r0.xxxy, c6.x, t0.xxxy
mad r4.xy, -r0.xy, c6.y, t0.xy
mad r4.zw, -r0.xxxy, c6.z, t0.xxxy
mad r5.xy, -r0.xy, c6.w, t0.xy
mad r5.zw, -r0.xxxy, c7.x, t0.xxxy
mad r6.xy, -r0.xy, c7.y, t0.xy
mad r6.zw, -r0.xxxy, c7.z, t0.xxxy
mad r7.xy, -r0.xy, c7.w, t0.xy
mad r7.zw, -r0.xxxy, c8.x, t0.xxxy
mov r9.xy, r0.zw
texld r8, r9, s0
texld r9, r1, s0
mov r8.xy, r1.zw
texld r1, r8, s0
texld r10, r2, s0
mov r1.xy, r2.zw
texld r2, r1, s0
texld r11, r3, s0
mov r1.xy, r3.zw
texld r3, r1, s0
texld r12, r4, s0
mov r1.xy, r4.zw
texld r4, r1, s0
texld r13, r5, s0
mov r1.xy, r5.zw
texld r5, r1, s0
texld r14, r6, s0
mov r1.xy, r6.zw
texld r6, r1, s0
texld r15, r7, s0
mov r1.xy, r7.zw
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
mad r1.xy, -r0.xy, r0.z, t0.xy
texld r1, r1, s0
add r0.w, c3.y, -r1.w
add r1.x, r0.z, c8.z
add r0.w, r0.z, -r0.w
cmp r0.w, r0.w, r1.x, r0.z
add r1.x, r0.w, c8.w
mad r1.yz, -r0.xxy, r1.x, t0.xxy
mov r3.xy, r1.yz
texld r2, r3, s0
add r1.y, c3.y, -r2.w
add r1.y, r1.x, -r1.y
cmp r0.w, r1.y, r0.w, r1.x
add r1.z, r0.w, c9.x
mad r2.xy, -r0.xy, r1.z, t0.xy
texld r2, r2, s0
add r1.w, c3.y, -r2.w
add r1.w, r1.z, -r1.w
cmp r0.w, r1.w, r0.w, r1.z
add r2.x, r0.w, c9.y
mad r2.yz, -r0.xxy, r2.x, t0.xxy
mov r4.xy, r2.yz
texld r3, r4, s0
add r2.y, c3.y, -r3.w
add r2.y, r2.x, -r2.y
cmp r0.w, r2.y, r0.w, r2.x
add r2.z, r0.w, c9.z
mad r3.xy, -r0.xy, r2.z, t0.xy
texld r3, r3, s0
add r2.w, c3.y, -r3.w
add r2.w, r2.z, -r2.w
cmp r0.w, r2.w, r0.w, r2.z
add r0.w, r0.w, c9.w
mad r3.xy, -r0.xy, r0.w, t0.xy
texld r3, r3, s0
cmp r0.z, r1.y, r1.x, r0.z
cmp r0.z, r1.w, r1.z, r0.z
cmp r0.z, r2.y, r2.x, r0.z
cmp r0.z, r2.w, r2.z, r0.z
add r1.x, c3.y, -r3.w
add r1.x, r0.w, -r1.x
cmp r0.z, r1.x, r0.w, r0.z
mad r0.xy, -r0.xy, r0.z, t0.xy
texld r1, r0, s0
texld r0, r0, s1
mad r1.xyz, r1.xyz, c4.z, c4.y
nrm r2.xyz, r1.xyz
nrm r1.xyz, t2.xyz
dp3 r1.x, r2.xyz, r1.xyz
max r1.x, r1.x, c4.x
mov r2.x, c2.x
mad r1.xyz, c1.xyz, r1.x, r2.x
mul r1.xyz, r0.xyz, r1.xyz
mov r1.w, r0.w
mov oC0, r1
// smcheck: 179 slots (23 texture, 156 arithmetic)
// emit_asm: 25 legalisation slots not in that count (14 constant port, 10 texld coordinate, 1 vec of a computed value)

