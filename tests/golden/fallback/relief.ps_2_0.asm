ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0.14285659790039062, 1, -0.0040000000000000036, 0.8531434020996094
def c4, 0, -1, 2, 0.28571319580078125
def c5, 0.4285697937011719, 0.5714263916015625, 0.7142791748046875, 0.8571319580078125
def c6, 0.996, 0, 0, 0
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
mov r5.x, r0.z
mov r5.y, r0.w
texld r4, r5, s0
texld r5, r1, s0
mov r4.x, r1.z
mov r4.y, r1.w
texld r1, r4, s0
texld r6, r2, s0
mov r1.x, r2.z
mov r1.y, r2.w
texld r2, r1, s0
texld r3, r3, s0
add r0.z, c3.y, -r4.w
add r0.z, c3.x, -r0.z
cmp r0.w, r0.z, c3.x, c3.y
add r1.x, c3.y, -r5.w
cmp r0.z, r0.z, c3.w, c3.z
add r1.x, c4.w, -r1.x
mov r2.x, c4.x
cmp r1.x, r1.x, c3.y, r2.x
cmp r0.z, r0.z, c4.x, r1.x
cmp r0.z, -r0.z, r0.w, c4.w
add r0.w, c3.y, -r1.w
add r2.x, c6.x, -r0.z
add r0.w, c5.x, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r2.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.x
add r0.w, c3.y, -r6.w
add r2.x, c6.x, -r0.z
add r0.w, c5.y, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r2.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.y
add r0.w, c3.y, -r2.w
add r3.x, c6.x, -r0.z
add r0.w, c5.z, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r3.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.z
add r0.w, c3.y, -r3.w
add r1.x, c6.x, -r0.z
add r0.w, c5.w, -r0.w
mov r1.w, c4.x
cmp r0.w, r0.w, c3.y, r1.w
cmp r0.w, r1.x, c4.x, r0.w
cmp r0.z, -r0.w, r0.z, c5.w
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
// smcheck: 67 slots (8 texture, 59 arithmetic)
// emit_asm: 15 legalisation slots not in that count (5 constant port, 3 swizzle split, 6 texld coordinate, 1 vec of a computed value)

