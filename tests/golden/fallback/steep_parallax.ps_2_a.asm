ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 53, -2, -3, -4
def c5, -5, -6, -7, -8
def c6, -9, -0.9811325073242188, -0.9622650146484375, -0.9433975219726562
def c7, -0.924530029296875, -0.9056625366210938, -0.8867950439453125, -0.8679275512695312
def c8, -0.84906005859375, -0.8301925659179688, -10, -0.8113250732421875
def c9, -11, -0.7924575805664062, -12, -0.773590087890625
def c10, -13, -0.7547225952148438, -14, -0.7358551025390625
def c11, -15, -0.7169876098632812, -16, -0.6981201171875
def c12, -17, -0.6792526245117188, -18, -0.6603851318359375
def c13, -19, -0.6415176391601562, -20, -0.622650146484375
def c14, -21, -0.6037826538085938, -22, -0.5849151611328125
def c15, -23, -0.5660476684570312, -24, -0.54718017578125
def c16, -25, -0.5283126831054688, -26, -0.5094451904296875
def c17, -27, -0.49057769775390625, -28, -0.471710205078125
def c18, -29, -0.45284271240234375, -30, -0.4339752197265625
def c19, -31, -0.41510772705078125, -32, -0.396240234375
def c20, -33, -0.37737274169921875, -34, -0.3585052490234375
def c21, -35, -0.33963775634765625, -36, -0.320770263671875
def c22, -37, -0.30190277099609375, -38, -0.2830352783203125
def c23, -39, -0.26416778564453125, -40, -0.24530029296875
def c24, -41, -0.22643280029296875, -42, -0.2075653076171875
def c25, -43, -0.18869781494140625, -44, -0.169830322265625
def c26, -45, -0.15096282958984375, -46, -0.1320953369140625
def c27, -47, -0.11322784423828125, -48, -0.0943603515625
def c28, -49, -0.07549285888671875, -50, -0.0566248893737793
def c29, -51, -0.037756919860839844, -52, -0.01888895034790039
def c30, -53, 0, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
mul r1.xy, r0.xy, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mul r0.xy, r1.xy, r1.z
dsx r0.zw, t0.xxxy
dsy r1.xy, t0.xy
add r1.zw, t0.xxxy, -r0.xxxy
mad r2.xy, r0.xy, c4.y, t0.xy
mad r2.zw, r0.xxxy, c4.z, t0.xxxy
mad r3.xy, r0.xy, c4.w, t0.xy
mad r3.zw, r0.xxxy, c5.x, t0.xxxy
mad r4.xy, r0.xy, c5.y, t0.xy
mad r4.zw, r0.xxxy, c5.z, t0.xxxy
mad r5.xy, r0.xy, c5.w, t0.xy
mad r5.zw, r0.xxxy, c6.x, t0.xxxy
mov r7.xy, r0.zw
texldd r6, t0, s0, r7, r1
mov r8.xy, r1.zw
mov r9.xy, r0.zw
texldd r7, r8, s0, r9, r1
mov r9.xy, r0.zw
texldd r8, r2, s0, r9, r1
mov r10.xy, r2.zw
mov r11.xy, r0.zw
texldd r9, r10, s0, r11, r1
mov r11.xy, r0.zw
texldd r10, r3, s0, r11, r1
mov r12.xy, r3.zw
mov r13.xy, r0.zw
texldd r11, r12, s0, r13, r1
mov r13.xy, r0.zw
texldd r12, r4, s0, r13, r1
mov r14.xy, r4.zw
mov r15.xy, r0.zw
texldd r13, r14, s0, r15, r1
mov r15.xy, r0.zw
texldd r14, r5, s0, r15, r1
mov r16.xy, r5.zw
mov r17.xy, r0.zw
texldd r15, r16, s0, r17, r1
add r16.x, r6.w, c3.z
cmp r1.zw, r16.x, t0.xxxy, r1.zzzw
cmp r6, r16.x, r6, r7
add r16.y, r7.w, c6.y
cmp r16.y, r16.y, c3.x, c3.y
cmp r7.x, r16.x, c3.x, r16.y
cmp r1.zw, -r7.x, r1.zzzw, r2.xxxy
cmp r6, -r7.x, r6, r8
add r2.x, r8.w, c6.z
cmp r2.x, r2.x, c3.x, r7.x
cmp r1.zw, -r2.x, r1.zzzw, r2.zzzw
cmp r6, -r2.x, r6, r9
add r2.y, r9.w, c6.w
cmp r2.x, r2.y, c3.x, r2.x
cmp r1.zw, -r2.x, r1.zzzw, r3.xxxy
cmp r6, -r2.x, r6, r10
add r3.x, r10.w, c7.x
cmp r3.x, r3.x, c3.x, r2.x
cmp r1.zw, -r3.x, r1.zzzw, r3.zzzw
cmp r2, -r3.x, r6, r11
add r3.y, r11.w, c7.y
cmp r3.x, r3.y, c3.x, r3.x
cmp r1.zw, -r3.x, r1.zzzw, r4.xxxy
cmp r2, -r3.x, r2, r12
add r4.x, r12.w, c7.z
cmp r4.x, r4.x, c3.x, r3.x
cmp r1.zw, -r4.x, r1.zzzw, r4.zzzw
cmp r2, -r4.x, r2, r13
add r4.y, r13.w, c7.w
cmp r3.x, r4.y, c3.x, r4.x
cmp r1.zw, -r3.x, r1.zzzw, r5.xxxy
cmp r2, -r3.x, r2, r14
add r5.x, r14.w, c8.x
cmp r5.x, r5.x, c3.x, r3.x
cmp r1.zw, -r5.x, r1.zzzw, r5.zzzw
cmp r2, -r5.x, r2, r15
add r5.y, r15.w, c8.y
cmp r3.x, r5.y, c3.x, r5.x
mad r3.yz, r0.xxy, c8.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c8.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c9.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c9.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c9.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c9.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c10.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c10.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c10.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c10.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c11.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c11.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c11.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c11.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c12.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c12.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c12.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c12.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c13.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c13.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c13.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c13.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c14.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c14.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c14.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c14.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c15.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c15.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c15.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c15.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c16.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c16.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c16.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c16.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c17.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c17.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c17.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c17.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c18.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c18.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c18.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c18.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c19.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c19.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c19.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c19.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c20.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c20.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c20.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c20.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c21.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c21.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c21.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c21.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c22.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c22.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c22.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c22.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c23.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c23.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c23.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c23.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c24.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c24.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c24.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c24.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c25.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c25.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c25.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c25.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c26.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c26.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c26.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c26.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c27.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c27.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c27.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c27.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c28.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c28.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c28.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c28.w
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c29.x, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c29.y
cmp r3.x, r3.y, c3.x, r3.x
mad r3.yz, r0.xxy, c29.z, t0.xxy
mov r5.xy, r3.yz
mov r6.xy, r0.zw
texldd r4, r5, s0, r6, r1
cmp r1.zw, -r3.x, r1.zzzw, r3.yyyz
cmp r2, -r3.x, r2, r4
add r3.y, r4.w, c29.w
cmp r3.x, r3.y, c3.x, r3.x
mad r0.xy, r0.xy, c30.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r0, s0, r5, r1
cmp r0.xy, -r3.x, r1.zw, r0.xy
cmp r2.xyz, -r3.x, r2.xyz, r4.xyz
mad r2.xyz, r2.xyz, c3.w, c3.z
nrm r3.xyz, r2.xyz
mov r2.xy, r0.zw
texldd r0, r0, s1, r2, r1
nrm r1.xyz, t2.xyz
dp3 r1.x, r3.xyz, r1.xyz
max r1.x, r1.x, c3.x
mov r2.x, c2.x
mad r1.xyz, c1.xyz, r1.x, r2.x
mul r1.xyz, r0.xyz, r1.xyz
mov r1.w, r0.w
mov oC0, r1
// smcheck: 454 slots (55 texture, 399 arithmetic)
// emit_asm: 104 legalisation slots not in that count (55 gradient operand, 48 texld coordinate, 1 vec of a computed value)

