ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 29, -2, -3, -4
def c5, -5, -6, -7, -8
def c6, -9, -10, -11, -12
def c7, -13, -14, -0.96551513671875, -0.9310302734375
def c8, -0.89654541015625, -0.862060546875, -0.82757568359375, -0.7930908203125
def c9, -0.75860595703125, -0.72412109375, -0.68963623046875, -0.6551513671875
def c10, -0.62066650390625, -0.586181640625, -0.55169677734375, -0.5172119140625
def c11, -15, -0.48272705078125, -16, -0.4482421875
def c12, -17, -0.41375732421875, -18, -0.3792724609375
def c13, -19, -0.34478759765625, -20, -0.310302734375
def c14, -21, -0.27581787109375, -22, -0.2413349151611328
def c15, -23, -0.20685195922851562, -24, -0.17236900329589844
def c16, -25, -0.13788604736328125, -26, -0.10340309143066406
def c17, -27, -0.06892013549804688, -28, -0.03443717956542969
def c18, -29, 0, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mul r0.xy, r1, r1.z
add r0.z, t0.x, -r0.x
add r0.w, t0.y, -r0.y
mad r1.xy, r0, c4.y, t0
mad r1.z, r0.x, c4.z, t0.x
mad r1.w, r0.y, c4.z, t0.y
mad r2.xy, r0, c4.w, t0
mad r2.z, r0.x, c5.x, t0.x
mad r2.w, r0.y, c5.x, t0.y
mad r3.xy, r0, c5.y, t0
mad r3.z, r0.x, c5.z, t0.x
mad r3.w, r0.y, c5.z, t0.y
mad r4.xy, r0, c5.w, t0
mad r4.z, r0.x, c6.x, t0.x
mad r4.w, r0.y, c6.x, t0.y
mad r5.xy, r0, c6.y, t0
mad r5.z, r0.x, c6.z, t0.x
mad r5.w, r0.y, c6.z, t0.y
mad r6.xy, r0, c6.w, t0
mad r6.z, r0.x, c7.x, t0.x
mad r6.w, r0.y, c7.x, t0.y
mad r7.xy, r0, c7.y, t0
texld r8, t0, s0
mov r10.x, r0.z
mov r10.y, r0.w
texld r9, r10, s0
texld r10, r1, s0
mov r12.x, r1.z
mov r12.y, r1.w
texld r11, r12, s0
texld r12, r2, s0
mov r14.x, r2.z
mov r14.y, r2.w
texld r13, r14, s0
texld r14, r3, s0
mov r16.x, r3.z
mov r16.y, r3.w
texld r15, r16, s0
texld r16, r4, s0
mov r18.x, r4.z
mov r18.y, r4.w
texld r17, r18, s0
texld r18, r5, s0
mov r20.x, r5.z
mov r20.y, r5.w
texld r19, r20, s0
texld r20, r6, s0
mov r22.x, r6.z
mov r22.y, r6.w
texld r21, r22, s0
texld r22, r7, s0
add r7.z, r8.w, c3.z
cmp r0.z, r7.z, t0.x, r0.z
cmp r0.w, r7.z, t0.y, r0.w
cmp r8, r7.z, r8, r9
add r7.w, r9.w, c7.z
cmp r7.w, r7.w, c3.x, c3.y
cmp r7.z, r7.z, c3.x, r7.w
cmp r0.z, -r7.z, r0.z, r1.x
cmp r0.w, -r7.z, r0.w, r1.y
cmp r8, -r7.z, r8, r10
add r7.w, r10.w, c7.w
cmp r1.x, r7.w, c3.x, r7.z
cmp r0.zw, -r1.x, r0, r1
cmp r8, -r1.x, r8, r11
add r7.z, r11.w, c8.x
cmp r7.z, r7.z, c3.x, r1.x
cmp r0.z, -r7.z, r0.z, r2.x
cmp r0.w, -r7.z, r0.w, r2.y
cmp r1, -r7.z, r8, r12
add r7.w, r12.w, c8.y
cmp r2.x, r7.w, c3.x, r7.z
cmp r0.zw, -r2.x, r0, r2
cmp r1, -r2.x, r1, r13
add r7.z, r13.w, c8.z
cmp r7.z, r7.z, c3.x, r2.x
cmp r0.z, -r7.z, r0.z, r3.x
cmp r0.w, -r7.z, r0.w, r3.y
cmp r1, -r7.z, r1, r14
add r7.w, r14.w, c8.w
cmp r3.x, r7.w, c3.x, r7.z
cmp r0.zw, -r3.x, r0, r3
cmp r1, -r3.x, r1, r15
add r7.z, r15.w, c9.x
cmp r7.z, r7.z, c3.x, r3.x
cmp r0.z, -r7.z, r0.z, r4.x
cmp r0.w, -r7.z, r0.w, r4.y
cmp r1, -r7.z, r1, r16
add r7.w, r16.w, c9.y
cmp r4.x, r7.w, c3.x, r7.z
cmp r0.zw, -r4.x, r0, r4
cmp r1, -r4.x, r1, r17
add r7.z, r17.w, c9.z
cmp r7.z, r7.z, c3.x, r4.x
cmp r0.z, -r7.z, r0.z, r5.x
cmp r0.w, -r7.z, r0.w, r5.y
cmp r1, -r7.z, r1, r18
add r7.w, r18.w, c9.w
cmp r5.x, r7.w, c3.x, r7.z
cmp r0.zw, -r5.x, r0, r5
cmp r1, -r5.x, r1, r19
add r7.z, r19.w, c10.x
cmp r7.z, r7.z, c3.x, r5.x
cmp r0.z, -r7.z, r0.z, r6.x
cmp r0.w, -r7.z, r0.w, r6.y
cmp r1, -r7.z, r1, r20
add r7.w, r20.w, c10.y
cmp r6.x, r7.w, c3.x, r7.z
cmp r0.zw, -r6.x, r0, r6
cmp r1, -r6.x, r1, r21
add r7.z, r21.w, c10.z
cmp r7.z, r7.z, c3.x, r6.x
cmp r0.z, -r7.z, r0.z, r7.x
cmp r0.w, -r7.z, r0.w, r7.y
cmp r1, -r7.z, r1, r22
add r7.x, r22.w, c10.w
cmp r2.x, r7.x, c3.x, r7.z
mad r2.yz, r0.zxyw, c11.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c11.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c11.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c11.w
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c12.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c12.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c12.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c12.w
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c13.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c13.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c13.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c13.w
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c14.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c14.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c14.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c14.w
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c15.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c15.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c15.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c15.w
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c16.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c16.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c16.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c16.w
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c17.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c17.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c17.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c17.w
cmp r2.x, r2.y, c3.x, r2.x
mad r0.xy, r0, c18.x, t0
texld r3, r0, s0
cmp r2.y, -r2.x, r0.z, r0.x
cmp r2.z, -r2.x, r0.w, r0.y
cmp r0.xyz, -r2.x, r1, r3
mad r0.xyz, r0, c3.w, c3.z
nrm r1.xyz, r0
mov r3.xy, r2.yzxw
texld r0, r3, s1
nrm r2.xyz, t2
dp3 r1.x, r1, r2
max r1.x, r1.x, c3.x
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 196 slots (31 texture, 165 arithmetic)
// emit_asm: 60 legalisation slots not in that count (30 swizzle split, 29 texld coordinate, 1 vec of a computed value)

