ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 47, -0.9787216186523438, -0.9574432373046875, -0.9361648559570312
def c5, -0.914886474609375, -0.8936080932617188, -0.8723297119140625, -0.8510513305664062
def c6, -0.82977294921875, -0.8084945678710938, -0.7872161865234375, -0.7659378051757812
def c7, -0.744659423828125, -0.7233810424804688, -0.7021026611328125, -0.6808242797851562
def c8, -0.6595458984375, -0.6382675170898438, -0.6169891357421875, -0.5957107543945312
def c9, -0.574432373046875, -0.5531539916992188, -0.5318756103515625, -0.5105972290039062
def c10, -0.48931884765625, -0.46804046630859375, -0.4467620849609375, -0.42548370361328125
def c11, -0.404205322265625, -0.38292694091796875, -0.3616485595703125, -0.34037017822265625
def c12, -0.319091796875, -0.29781341552734375, -0.2765350341796875, -0.25525665283203125
def c13, -0.2339801788330078, -0.21270370483398438, -0.19142723083496094, -0.1701507568359375
def c14, -0.14887428283691406, -0.12759780883789062, -0.10632133483886719, -0.08504486083984375
def c15, -0.06376838684082031, -0.042491912841796875, -0.021215200424194336, 5
def c16, 0.019999980926513672, -0.9800033569335938, 0.220001220703125, -0.779998779296875
def c17, 0.4200019836425781, -0.5800018310546875, 0.6200027465820312, -0.37999725341796875
def c18, 0.82000732421875, -0.17999267578125, 1.0200042724609375, 0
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
mov r7.xy, r0.zw
texldd r6, t0, s0, r0, r7
mov r8.xy, r0.zw
texldd r7, r2, s0, r0, r8
mov r9.xy, r2.zw
mov r10.xy, r0.zw
texldd r8, r9, s0, r0, r10
mov r10.xy, r0.zw
texldd r9, r3, s0, r0, r10
mov r11.xy, r3.zw
mov r12.xy, r0.zw
texldd r10, r11, s0, r0, r12
mov r12.xy, r0.zw
texldd r11, r4, s0, r0, r12
mov r13.xy, r4.zw
mov r14.xy, r0.zw
texldd r12, r13, s0, r0, r14
mov r14.xy, r0.zw
texldd r13, r5, s0, r0, r14
mov r15.xy, r5.zw
mov r16.xy, r0.zw
texldd r14, r15, s0, r0, r16
nrm r15.xyz, t2.xyz
add r1.w, r6.w, c3.z
cmp r6, r1.w, r6, r7
cmp r2.xy, r1.w, t0.xy, r2.xy
add r15.w, r7.w, c4.y
cmp r15.w, r15.w, c3.x, c3.y
cmp r1.w, r1.w, c3.x, r15.w
cmp r6, -r1.w, r6, r8
cmp r2.xy, -r1.w, r2.xy, r2.zw
add r15.w, r8.w, c4.z
cmp r1.w, r15.w, c3.x, r1.w
cmp r6, -r1.w, r6, r9
cmp r3.xy, -r1.w, r2.xy, r3.xy
add r15.w, r9.w, c4.w
cmp r1.w, r15.w, c3.x, r1.w
cmp r2, -r1.w, r6, r10
cmp r3.xy, -r1.w, r3.xy, r3.zw
add r15.w, r10.w, c5.x
cmp r1.w, r15.w, c3.x, r1.w
cmp r2, -r1.w, r2, r11
cmp r4.xy, -r1.w, r3.xy, r4.xy
add r15.w, r11.w, c5.y
cmp r1.w, r15.w, c3.x, r1.w
cmp r2, -r1.w, r2, r12
cmp r3.xy, -r1.w, r4.xy, r4.zw
add r15.w, r12.w, c5.z
cmp r1.w, r15.w, c3.x, r1.w
cmp r2, -r1.w, r2, r13
cmp r5.xy, -r1.w, r3.xy, r5.xy
add r15.w, r13.w, c5.w
cmp r1.w, r15.w, c3.x, r1.w
cmp r2, -r1.w, r2, r14
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r14.w, c6.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c6.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c6.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c6.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c7.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c7.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c7.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c7.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c8.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c8.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c8.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c8.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c9.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c9.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c9.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c9.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c10.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c10.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c10.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c10.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c11.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c11.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c11.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c11.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c12.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c12.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c12.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c12.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c13.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c13.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c13.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c13.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c14.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c14.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c14.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c14.w
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c15.x
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c15.y
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r0, r6
cmp r2, -r1.w, r2, r3
cmp r5.xy, -r1.w, r5.xy, r5.zw
add r15.w, r3.w, c15.z
cmp r1.w, r15.w, c3.x, r1.w
mad r5.zw, -r1.xxxy, r1.z, r5.zzzw
mov r1.xy, r5.zw
mov r4.xy, r0.zw
texldd r3, r1, s0, r0, r4
cmp r2, -r1.w, r2, r3
cmp r1.xy, -r1.w, r5.xy, r5.zw
mad r3.xyz, r2.xyz, c3.w, c3.z
nrm r4.xyz, r3.xyz
mov r5.xy, r0.zw
texldd r3, r1, s1, r0, r5
dp3 r15.w, r4.xyz, r15.xyz
max r15.w, r15.w, c3.x
mul r1.zw, r15.xxxy, c0.x
mul r15.x, r15.z, c15.w
rcp r15.x, r15.x
add r15.y, r2.w, c16.x
add r15.z, r2.w, -r15.y
add r4.x, r2.w, c16.y
cmp r4.x, r4.x, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.x
add r4.x, r2.w, c16.z
mad r1.xy, r1.zw, r15.x, r1.xy
mov r6.xy, r0.zw
texldd r5, r1, s0, r0, r6
cmp r15.y, -r15.z, r15.y, r4.x
cmp r4.y, -r15.z, r2.w, r5.w
add r4.x, r5.w, -r4.x
add r4.z, r2.w, c16.w
cmp r4.z, r4.z, c3.x, c3.y
cmp r4.x, r4.x, c3.x, r4.z
mul r15.z, r15.z, r4.x
add r4.x, r2.w, c17.x
mad r1.xy, r1.zw, r15.x, r1.xy
mov r6.xy, r0.zw
texldd r5, r1, s0, r0, r6
cmp r15.y, -r15.z, r15.y, r4.x
cmp r4.y, -r15.z, r4.y, r5.w
add r4.x, r5.w, -r4.x
add r4.z, r2.w, c17.y
cmp r4.z, r4.z, c3.x, c3.y
cmp r4.x, r4.x, c3.x, r4.z
mul r15.z, r15.z, r4.x
add r4.x, r2.w, c17.z
mad r1.xy, r1.zw, r15.x, r1.xy
mov r6.xy, r0.zw
texldd r5, r1, s0, r0, r6
cmp r15.y, -r15.z, r15.y, r4.x
cmp r4.y, -r15.z, r4.y, r5.w
add r4.x, r5.w, -r4.x
add r4.z, r2.w, c17.w
cmp r4.z, r4.z, c3.x, c3.y
cmp r4.x, r4.x, c3.x, r4.z
mul r15.z, r15.z, r4.x
add r4.x, r2.w, c18.x
mad r1.xy, r1.zw, r15.x, r1.xy
mov r6.xy, r0.zw
texldd r5, r1, s0, r0, r6
cmp r15.y, -r15.z, r15.y, r4.x
cmp r4.y, -r15.z, r4.y, r5.w
add r4.x, r5.w, -r4.x
add r4.z, r2.w, c18.y
cmp r4.z, r4.z, c3.x, c3.y
cmp r4.x, r4.x, c3.x, r4.z
mul r15.z, r15.z, r4.x
add r4.x, r2.w, c18.z
mad r4.zw, r1.zzzw, r15.x, r1.xxxy
mov r1.xy, r4.zw
mov r2.xy, r0.zw
texldd r0, r1, s0, r0, r2
cmp r15.x, -r15.z, r15.y, r4.x
cmp r15.y, -r15.z, r4.y, r0.w
add r15.x, r15.y, -r15.x
cmp r15.x, r15.x, c3.x, c3.y
cmp r15.x, -r15.w, c3.x, r15.x
mul r15.yzw, c1.xxyz, r15.w
mad r0.xyz, r15.yzw, r15.x, c2.x
mul r0.xyz, r3.xyz, r0.xyz
mov r0.w, r3.w
mov oC0, r0
// smcheck: 471 slots (54 texture, 417 arithmetic)
// emit_asm: 99 legalisation slots not in that count (54 gradient operand, 44 texld coordinate, 1 vec of a computed value)

