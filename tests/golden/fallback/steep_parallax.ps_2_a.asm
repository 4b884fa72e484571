ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 53, -0.9811325073242188, -0.9622650146484375, -0.9433975219726562
def c5, -0.924530029296875, -0.9056625366210938, -0.8867950439453125, -0.8679275512695312
def c6, -0.84906005859375, -0.8301925659179688, -0.8113250732421875, -0.7924575805664062
def c7, -0.773590087890625, -0.7547225952148438, -0.7358551025390625, -0.7169876098632812
def c8, -0.6981201171875, -0.6792526245117188, -0.6603851318359375, -0.6415176391601562
def c9, -0.622650146484375, -0.6037826538085938, -0.5849151611328125, -0.5660476684570312
def c10, -0.54718017578125, -0.5283126831054688, -0.5094451904296875, -0.49057769775390625
def c11, -0.471710205078125, -0.45284271240234375, -0.4339752197265625, -0.41510772705078125
def c12, -0.396240234375, -0.37737274169921875, -0.3585052490234375, -0.33963775634765625
def c13, -0.320770263671875, -0.30190277099609375, -0.2830352783203125, -0.26416778564453125
def c14, -0.24530029296875, -0.22643280029296875, -0.2075653076171875, -0.18869781494140625
def c15, -0.169830322265625, -0.15096282958984375, -0.1320953369140625, -0.11322784423828125
def c16, -0.0943603515625, -0.07549285888671875, -0.0566248893737793, -0.037756919860839844
def c17, -0.01888895034790039, 0, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
mul r1.xy, r0.xy, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
dsx r0.xy, t0.xy
dsy r0.zw, t0.xxxy
mad r2.xy, -r1.xy, r1.z, t0.xy
mad r2.zw, -r1.xxxy, r1.z, r2.xxxy
mad r3.xy, -r1.xy, r1.z, r2.zw
mad r3.zw, -r1.xxxy, r1.z, r3.xxxy
mad r4.xy, -r1.xy, r1.z, r3.zw
mad r4.zw, -r1.xxxy, r1.z, r4.xxxy
mad r5.xy, -r1.xy, r1.z, r4.zw
mad r5.zw, -r1.xxxy, r1.z, r5.xxxy
mad r6.xy, -r1.xy, r1.z, r5.zw
mov r8.xy, r0.zw
texldd r7, t0, s0, r0, r8
mov r9.xy, r0.zw
texldd r8, r2, s0, r0, r9
mov r10.xy, r2.zw
mov r11.xy, r0.zw
texldd r9, r10, s0, r0, r11
mov r11.xy, r0.zw
texldd r10, r3, s0, r0, r11
mov r12.xy, r3.zw
mov r13.xy, r0.zw
texldd r11, r12, s0, r0, r13
mov r13.xy, r0.zw
texldd r12, r4, s0, r0, r13
mov r14.xy, r4.zw
mov r15.xy, r0.zw
texldd r13, r14, s0, r0, r15
mov r15.xy, r0.zw
texldd r14, r5, s0, r0, r15
mov r16.xy, r5.zw
mov r17.xy, r0.zw
texldd r15, r16, s0, r0, r17
mov r17.xy, r0.zw
texldd r16, r6, s0, r0, r17
add r1.w, r7.w, c3.z
cmp r2.xy, r1.w, t0.xy, r2.xy
cmp r7, r1.w, r7, r8
add r6.z, r8.w, c4.y
cmp r6.z, r6.z, c3.x, c3.y
cmp r1.w, r1.w, c3.x, r6.z
cmp r6.zw, -r1.w, r2.xxxy, r2.zzzw
cmp r2, -r1.w, r7, r9
add r7.x, r9.w, c4.z
cmp r1.w, r7.x, c3.x, r1.w
cmp r3.xy, -r1.w, r6.zw, r3.xy
cmp r2, -r1.w, r2, r10
add r6.z, r10.w, c4.w
cmp r1.w, r6.z, c3.x, r1.w
cmp r6.zw, -r1.w, r3.xxxy, r3.zzzw
cmp r2, -r1.w, r2, r11
add r3.x, r11.w, c5.x
cmp r1.w, r3.x, c3.x, r1.w
cmp r4.xy, -r1.w, r6.zw, r4.xy
cmp r2, -r1.w, r2, r12
add r6.z, r12.w, c5.y
cmp r1.w, r6.z, c3.x, r1.w
cmp r6.zw, -r1.w, r4.xxxy, r4.zzzw
cmp r2, -r1.w, r2, r13
add r3.x, r13.w, c5.z
cmp r1.w, r3.x, c3.x, r1.w
cmp r5.xy, -r1.w, r6.zw, r5.xy
cmp r2, -r1.w, r2, r14
add r6.z, r14.w, c5.w
cmp r1.w, r6.z, c3.x, r1.w
cmp r6.zw, -r1.w, r5.xxxy, r5.zzzw
cmp r2, -r1.w, r2, r15
add r3.x, r15.w, c6.x
cmp r1.w, r3.x, c3.x, r1.w
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r16
add r3.x, r16.w, c6.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c6.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c6.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c7.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c7.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c7.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c7.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c8.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c8.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c8.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c8.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c9.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c9.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c9.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c9.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c10.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c10.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c10.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c10.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c11.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c11.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c11.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c11.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c12.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c12.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c12.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c12.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c13.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c13.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c13.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c13.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c14.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c14.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c14.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c14.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c15.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c15.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c15.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c15.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c16.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c16.y
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c16.z
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c16.w
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r2, -r1.w, r2, r3
add r3.x, r3.w, c17.x
cmp r1.w, r3.x, c3.x, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r1.xy, r0.zw
texldd r3, r6, s0, r0, r1
cmp r1.xy, -r1.w, r6.zw, r6.xy
cmp r2.xyz, -r1.w, r2.xyz, r3.xyz
mad r2.xyz, r2.xyz, c3.w, c3.z
nrm r3.xyz, r2.xyz
mov r2.xy, r0.zw
texldd r0, r1, s1, r0, r2
nrm r1.xyz, t2.xyz
dp3 r1.x, r3.xyz, r1.xyz
max r1.x, r1.x, c3.x
mov r2.x, c2.x
mad r1.xyz, c1.xyz, r1.x, r2.x
mul r1.xyz, r0.xyz, r1.xyz
mov r1.w, r0.w
mov oC0, r1
// smcheck: 453 slots (55 texture, 398 arithmetic)
// emit_asm: 60 legalisation slots not in that count (55 gradient operand, 4 texld coordinate, 1 vec of a computed value)

