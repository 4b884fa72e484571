ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 29, -0.96551513671875, -0.9310302734375, -0.89654541015625
def c5, -0.862060546875, -0.82757568359375, -0.7930908203125, -0.75860595703125
def c6, -0.72412109375, -0.68963623046875, -0.6551513671875, -0.62066650390625
def c7, -0.586181640625, -0.55169677734375, -0.5172119140625, -0.48272705078125
def c8, -0.4482421875, -0.41375732421875, -0.3792724609375, -0.34478759765625
def c9, -0.310302734375, -0.27581787109375, -0.2413349151611328, -0.20685195922851562
def c10, -0.17236900329589844, -0.13788604736328125, -0.10340309143066406, -0.06892013549804688
def c11, -0.03443717956542969, 0, 0, 0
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
mad r3.x, -r1.x, r1.z, r2.z
mad r3.y, -r1.y, r1.z, r2.w
mad r3.z, -r1.x, r1.z, r3.x
mad r3.w, -r1.y, r1.z, r3.y
mad r4.x, -r1.x, r1.z, r3.z
mad r4.y, -r1.y, r1.z, r3.w
mad r4.z, -r1.x, r1.z, r4.x
mad r4.w, -r1.y, r1.z, r4.y
mad r5.x, -r1.x, r1.z, r4.z
mad r5.y, -r1.y, r1.z, r4.w
mad r5.z, -r1.x, r1.z, r5.x
mad r5.w, -r1.y, r1.z, r5.y
mad r6.x, -r1.x, r1.z, r5.z
mad r6.y, -r1.y, r1.z, r5.w
mad r6.z, -r1.x, r1.z, r6.x
mad r6.w, -r1.y, r1.z, r6.y
mad r7.x, -r1.x, r1.z, r6.z
mad r7.y, -r1.y, r1.z, r6.w
mad r7.z, -r1.x, r1.z, r7.x
mad r7.w, -r1.y, r1.z, r7.y
texld r8, t0, s0
texld r9, r0, s0
mov r11.x, r0.z
mov r11.y, r0.w
texld r10, r11, s0
texld r11, r2, s0
mov r13.x, r2.z
mov r13.y, r2.w
texld r12, r13, s0
texld r13, r3, s0
mov r15.x, r3.z
mov r15.y, r3.w
texld r14, r15, s0
texld r15, r4, s0
mov r17.x, r4.z
mov r17.y, r4.w
texld r16, r17, s0
texld r17, r5, s0
mov r19.x, r5.z
mov r19.y, r5.w
texld r18, r19, s0
texld r19, r6, s0
mov r21.x, r6.z
mov r21.y, r6.w
texld r20, r21, s0
texld r21, r7, s0
mov r23.x, r7.z
mov r23.y, r7.w
texld r22, r23, s0
add r1.w, r8.w, c3.z
cmp r0.xy, r1.w, t0, r0
cmp r8, r1.w, r8, r9
add r9.x, r9.w, c4.y
cmp r9.x, r9.x, c3.x, c3.y
cmp r1.w, r1.w, c3.x, r9.x
cmp r0.x, -r1.w, r0.x, r0.z
cmp r0.y, -r1.w, r0.y, r0.w
cmp r8, -r1.w, r8, r10
add r0.z, r10.w, c4.z
cmp r1.w, r0.z, c3.x, r1.w
cmp r2.xy, -r1.w, r0, r2
cmp r0, -r1.w, r8, r11
add r8.x, r11.w, c4.w
cmp r1.w, r8.x, c3.x, r1.w
cmp r2.x, -r1.w, r2.x, r2.z
cmp r2.y, -r1.w, r2.y, r2.w
cmp r0, -r1.w, r0, r12
add r2.z, r12.w, c5.x
cmp r1.w, r2.z, c3.x, r1.w
cmp r3.xy, -r1.w, r2, r3
cmp r0, -r1.w, r0, r13
add r2.x, r13.w, c5.y
cmp r1.w, r2.x, c3.x, r1.w
cmp r2.x, -r1.w, r3.x, r3.z
cmp r2.y, -r1.w, r3.y, r3.w
cmp r0, -r1.w, r0, r14
add r2.z, r14.w, c5.z
cmp r1.w, r2.z, c3.x, r1.w
cmp r4.xy, -r1.w, r2, r4
cmp r0, -r1.w, r0, r15
add r2.x, r15.w, c5.w
cmp r1.w, r2.x, c3.x, r1.w
cmp r2.x, -r1.w, r4.x, r4.z
cmp r2.y, -r1.w, r4.y, r4.w
cmp r0, -r1.w, r0, r16
add r2.z, r16.w, c6.x
cmp r1.w, r2.z, c3.x, r1.w
cmp r5.xy, -r1.w, r2, r5
cmp r0, -r1.w, r0, r17
add r2.x, r17.w, c6.y
cmp r1.w, r2.x, c3.x, r1.w
cmp r2.x, -r1.w, r5.x, r5.z
cmp r2.y, -r1.w, r5.y, r5.w
cmp r0, -r1.w, r0, r18
add r2.z, r18.w, c6.z
cmp r1.w, r2.z, c3.x, r1.w
cmp r6.xy, -r1.w, r2, r6
cmp r0, -r1.w, r0, r19
add r2.x, r19.w, c6.w
cmp r1.w, r2.x, c3.x, r1.w
cmp r2.x, -r1.w, r6.x, r6.z
cmp r2.y, -r1.w, r6.y, r6.w
cmp r0, -r1.w, r0, r20
add r2.z, r20.w, c7.x
cmp r1.w, r2.z, c3.x, r1.w
cmp r7.xy, -r1.w, r2, r7
cmp r0, -r1.w, r0, r21
add r2.x, r21.w, c7.y
cmp r1.w, r2.x, c3.x, r1.w
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r22
add r2.x, r22.w, c7.z
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c7.w
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c8.x
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c8.y
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c8.z
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c8.w
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c9.x
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c9.y
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c9.z
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c9.w
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c10.x
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c10.y
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c10.z
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c10.w
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r0, -r1.w, r0, r2
add r2.x, r2.w, c11.x
cmp r1.w, r2.x, c3.x, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r1.x, r7.z
mov r1.y, r7.w
texld r2, r1, s0
cmp r1.x, -r1.w, r7.x, r7.z
cmp r1.y, -r1.w, r7.y, r7.w
cmp r0.xyz, -r1.w, r0, r2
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
// smcheck: 195 slots (31 texture, 164 arithmetic)
// emit_asm: 95 legalisation slots not in that count (50 swizzle split, 44 texld coordinate, 1 vec of a computed value)

