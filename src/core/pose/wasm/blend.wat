;; The pose kernels of the wasm arena (src/core/pose/wasm/wasm-pose-arena.ts), WebAssembly SIMD:
;;   blendLinear  the linear pass of the n-way pose blend (src/core/pose/blend.ts)
;;   sampleClip   the per-channel loop of sampleClip (src/core/clip/sample.ts)
;;   skin         computeWorldMatrices then computeSkinningMatrices (src/core/skeleton/fk.ts)
;; Assembled by scripts/build-wasm.mjs into blend-wasm-bytes.ts; keep the module under 4 KB
;; (Chrome refuses synchronous compiles above that on the main thread).
;;
;; Each reproduces its JS function bit for bit: JS computes in float64, so these do too (f64x2
;; pairs or scalars), with the same operations in the same order per value, a float32 store
;; wherever JS stores into a Float32Array and a float32 reload wherever JS reads one back.
;; Wasm has no fused multiply-add and JS may not fuse either, so equal order is equal bits.
;;
;; blendLinear: the loop is joint-major (per joint, over its owners in input order) where the
;; JS loop is input-major; each joint's sums see the same terms in the same order either way,
;; and the accumulators stay in registers instead of scratch memory.
;;
;; Memory (imported; sized once by the arena, never grown):
;;   [0, 4096)  per-call table, written by the arena just before each call:
;;              blendLinear: 256 slots of 16 bytes:
;;                +0 i32 byte offset of the input's r, +4 i32 byte offset of its t,
;;                +8 f64 weight (0 when the input is skipped: weight not > 0 or infinite)
;;              sampleClip: +0 f64 a (weight of key k1), +8 f64 b = 1 - a, +16 i32 k0, +20 i32 k1
;;              skin: [256, 512) is its store table (see skin)
;;   elsewhere  poses (r 16-byte aligned; t padded by one float so a v128 load at the last
;;              joint stays in bounds; lane 3 of such a load is never used), bound layouts,
;;              clips, skeletons and matrices (wasm-clip-skin.ts has their encodings).
;;   A bound layout:
;;                +0 i32 number of entries, then from +16 one entry per union joint j:
;;                +0 i32 12*j, +4 i32 16*j, +8 i32 owner count n (>= 1),
;;                +12 n u8 owner input indices (non-additive, ascending), padded to 4 bytes
;;   A bound clip: +0 i32 r data, +4 i32 t data (0: none; padded by one float), +8 i32 entry
;;                count m, +12 i32 channels per frame, then from +16 m entries (i32 channel c,
;;                i32 joint j), the channels whose target is not -1, in channel order.
;;   A bound skeleton: +0 i32 pair count n, +4 i32 inverse bind matrices (192 bytes per
;;                pair: f64x2 (joint, joint2) for rows 0-2 of columns 0-3), then from +16 n
;;                pairs of i32 (joint, joint2, parent, parent2), a parent -1 for roots.
;;   Matrices: 16 floats per joint, column-major.
(module
  (import "env" "memory" (memory 1))
  (func (export "blendLinear")
    (param $outR i32) (param $outT i32) (param $lay i32) (param $refValid i32)
    (local $p i32) (local $cnt i32) (local $j12 i32) (local $j16 i32)
    (local $o i32) (local $oend i32) (local $slot i32)
    (local $w f64) (local $d f64) (local $x f64) (local $y f64) (local $z f64) (local $qw f64)
    (local $len2 f64) (local $wsum f64) (local $inv f64)
    (local $ref v128) (local $refLo v128) (local $refHi v128) (local $q v128) (local $t v128)
    (local $qLo v128) (local $qHi v128) (local $pLo v128) (local $pHi v128)
    (local $sv v128) (local $wv v128)
    (local $aR01 v128) (local $aR23 v128) (local $aT01 v128) (local $aT2W v128)
    (local.set $cnt (i32.load (local.get $lay)))
    (local.set $p (i32.add (local.get $lay) (i32.const 16)))
    (block $done
      (br_if $done (i32.eqz (local.get $cnt)))
      (loop $joint
        (local.set $j12 (i32.load (local.get $p)))
        (local.set $j16 (i32.load offset=4 (local.get $p)))
        (local.set $o (i32.add (local.get $p) (i32.const 12)))
        (local.set $oend (i32.add (local.get $o) (i32.load offset=8 (local.get $p))))
        ;; hemisphere reference: the previous output, else the first owner's rotation
        (local.set $slot (i32.shl (i32.load8_u (local.get $o)) (i32.const 4)))
        (local.set $ref (v128.load (i32.add (local.get $j16)
          (select (local.get $outR) (i32.load (local.get $slot)) (local.get $refValid)))))
        (local.set $refLo (f64x2.promote_low_f32x4 (local.get $ref)))
        (local.set $refHi (f64x2.promote_low_f32x4
          (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $ref) (local.get $ref))))
        (local.set $aR01 (v128.const i64x2 0 0))
        (local.set $aR23 (v128.const i64x2 0 0))
        (local.set $aT01 (v128.const i64x2 0 0))
        (local.set $aT2W (v128.const i64x2 0 0))
        (loop $input
          (local.set $slot (i32.shl (i32.load8_u (local.get $o)) (i32.const 4)))
          (local.set $w (f64.load offset=8 (local.get $slot)))
          (if (f64.gt (local.get $w) (f64.const 0))
            (then
              (local.set $q (v128.load (i32.add (i32.load (local.get $slot)) (local.get $j16))))
              (local.set $t (v128.load (i32.add (i32.load offset=4 (local.get $slot)) (local.get $j12))))
              (local.set $qLo (f64x2.promote_low_f32x4 (local.get $q)))
              (local.set $qHi (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $q) (local.get $q))))
              ;; d = ((x*rx + y*ry) + z*rz) + w*rw, the JS kernel's order
              (local.set $pLo (f64x2.mul (local.get $qLo) (local.get $refLo)))
              (local.set $pHi (f64x2.mul (local.get $qHi) (local.get $refHi)))
              (local.set $d (f64.add (f64.add (f64.add
                (f64x2.extract_lane 0 (local.get $pLo)) (f64x2.extract_lane 1 (local.get $pLo)))
                (f64x2.extract_lane 0 (local.get $pHi))) (f64x2.extract_lane 1 (local.get $pHi))))
              (local.set $sv (f64x2.splat
                (select (f64.neg (local.get $w)) (local.get $w) (f64.lt (local.get $d) (f64.const 0)))))
              (local.set $wv (f64x2.splat (local.get $w)))
              (local.set $aR01 (f64x2.add (local.get $aR01) (f64x2.mul (local.get $qLo) (local.get $sv))))
              (local.set $aR23 (f64x2.add (local.get $aR23) (f64x2.mul (local.get $qHi) (local.get $sv))))
              (local.set $aT01 (f64x2.add (local.get $aT01)
                (f64x2.mul (f64x2.promote_low_f32x4 (local.get $t)) (local.get $wv))))
              ;; [t.z, 1] * w adds w to the weight sum in lane 1
              (local.set $aT2W (f64x2.add (local.get $aT2W) (f64x2.mul (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 28 29 30 31 8 9 10 11 28 29 30 31
                  (local.get $t) (v128.const f32x4 1 1 1 1)))
                (local.get $wv))))))
          (local.set $o (i32.add (local.get $o) (i32.const 1)))
          (br_if $input (i32.lt_u (local.get $o) (local.get $oend))))
        (local.set $wsum (f64x2.extract_lane 1 (local.get $aT2W)))
        (local.set $x (f64x2.extract_lane 0 (local.get $aR01)))
        (local.set $y (f64x2.extract_lane 1 (local.get $aR01)))
        (local.set $z (f64x2.extract_lane 0 (local.get $aR23)))
        (local.set $qw (f64x2.extract_lane 1 (local.get $aR23)))
        (local.set $len2 (f64.add (f64.add (f64.add
          (f64.mul (local.get $x) (local.get $x)) (f64.mul (local.get $y) (local.get $y)))
          (f64.mul (local.get $z) (local.get $z))) (f64.mul (local.get $qw) (local.get $qw))))
        (if (i32.and (f64.gt (local.get $wsum) (f64.const 0)) (f64.gt (local.get $len2) (f64.const 1e-24)))
          (then
            (local.set $inv (f64.div (f64.const 1) (local.get $wsum)))
            (v128.store64_lane 0 (i32.add (local.get $outT) (local.get $j12))
              (f32x4.demote_f64x2_zero (f64x2.mul (local.get $aT01) (f64x2.splat (local.get $inv)))))
            (f32.store offset=8 (i32.add (local.get $outT) (local.get $j12))
              (f32.demote_f64 (f64.mul (f64x2.extract_lane 0 (local.get $aT2W)) (local.get $inv))))
            (local.set $sv (f64x2.splat (f64.div (f64.const 1) (f64.sqrt (local.get $len2)))))
            (v128.store (i32.add (local.get $outR) (local.get $j16))
              (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
                (f32x4.demote_f64x2_zero (f64x2.mul (local.get $aR01) (local.get $sv)))
                (f32x4.demote_f64x2_zero (f64x2.mul (local.get $aR23) (local.get $sv))))))
          (else
            ;; no usable weight or a vanishing sum: the first owner, whole
            (local.set $slot (i32.shl (i32.load8_u offset=12 (local.get $p)) (i32.const 4)))
            (local.set $t (v128.load (i32.add (i32.load offset=4 (local.get $slot)) (local.get $j12))))
            (v128.store64_lane 0 (i32.add (local.get $outT) (local.get $j12)) (local.get $t))
            (f32.store offset=8 (i32.add (local.get $outT) (local.get $j12)) (f32x4.extract_lane 2 (local.get $t)))
            (v128.store (i32.add (local.get $outR) (local.get $j16))
              (v128.load (i32.add (i32.load (local.get $slot)) (local.get $j16))))))
        (local.set $p (i32.and (i32.add (local.get $oend) (i32.const 3)) (i32.const -4)))
        (local.set $cnt (i32.sub (local.get $cnt) (i32.const 1)))
        (br_if $joint (local.get $cnt)))))

  ;; sampleClip's channel loop: per entry, the nlerp of keys k0 and k1 along the shorter arc
  ;; and, when the clip has translations, their lerp. Rotations and translations of a channel
  ;; go together where JS runs two loops: they write different arrays, so the order is moot.
  (func (export "sampleClip") (param $clip i32) (param $outR i32) (param $outT i32)
    (local $e i32) (local $end i32) (local $nc i32) (local $c i32) (local $j i32)
    (local $r0 i32) (local $r1 i32) (local $tb i32) (local $t0 i32) (local $t1 i32)
    (local $a f64) (local $na f64) (local $d f64)
    (local $av v128) (local $bv v128) (local $sv v128) (local $q v128)
    (local $lo0 v128) (local $hi0 v128) (local $lo1 v128) (local $hi1 v128)
    (local.set $a (f64.load (i32.const 0)))
    (local.set $na (f64.neg (local.get $a)))
    (local.set $av (f64x2.splat (local.get $a)))
    (local.set $bv (f64x2.splat (f64.load offset=8 (i32.const 0))))
    (local.set $nc (i32.load offset=12 (local.get $clip)))
    (local.set $r0 (i32.add (i32.load (local.get $clip))
      (i32.shl (i32.mul (i32.load offset=16 (i32.const 0)) (local.get $nc)) (i32.const 4))))
    (local.set $r1 (i32.add (i32.load (local.get $clip))
      (i32.shl (i32.mul (i32.load offset=20 (i32.const 0)) (local.get $nc)) (i32.const 4))))
    (local.set $tb (i32.load offset=4 (local.get $clip)))
    (local.set $t0 (i32.add (local.get $tb)
      (i32.mul (i32.mul (i32.load offset=16 (i32.const 0)) (local.get $nc)) (i32.const 12))))
    (local.set $t1 (i32.add (local.get $tb)
      (i32.mul (i32.mul (i32.load offset=20 (i32.const 0)) (local.get $nc)) (i32.const 12))))
    (local.set $e (i32.add (local.get $clip) (i32.const 16)))
    (local.set $end (i32.add (local.get $e) (i32.shl (i32.load offset=8 (local.get $clip)) (i32.const 3))))
    (block $done
      (br_if $done (i32.ge_u (local.get $e) (local.get $end)))
      (loop $ch
        (local.set $c (i32.load (local.get $e)))
        (local.set $j (i32.load offset=4 (local.get $e)))
        (local.set $q (v128.load (i32.add (local.get $r0) (i32.shl (local.get $c) (i32.const 4)))))
        (local.set $lo0 (f64x2.promote_low_f32x4 (local.get $q)))
        (local.set $hi0 (f64x2.promote_low_f32x4
          (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $q) (local.get $q))))
        (local.set $q (v128.load (i32.add (local.get $r1) (i32.shl (local.get $c) (i32.const 4)))))
        (local.set $lo1 (f64x2.promote_low_f32x4 (local.get $q)))
        (local.set $hi1 (f64x2.promote_low_f32x4
          (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $q) (local.get $q))))
        ;; d = ((x0*x1 + y0*y1) + z0*z1) + w0*w1; d < 0 flips the second key's weight
        (local.set $sv (f64x2.mul (local.get $lo0) (local.get $lo1)))
        (local.set $q (f64x2.mul (local.get $hi0) (local.get $hi1)))
        (local.set $d (f64.add (f64.add (f64.add
          (f64x2.extract_lane 0 (local.get $sv)) (f64x2.extract_lane 1 (local.get $sv)))
          (f64x2.extract_lane 0 (local.get $q))) (f64x2.extract_lane 1 (local.get $q))))
        (local.set $sv (f64x2.splat
          (select (local.get $na) (local.get $a) (f64.lt (local.get $d) (f64.const 0)))))
        (local.set $lo0 (f64x2.add (f64x2.mul (local.get $lo0) (local.get $bv)) (f64x2.mul (local.get $lo1) (local.get $sv))))
        (local.set $hi0 (f64x2.add (f64x2.mul (local.get $hi0) (local.get $bv)) (f64x2.mul (local.get $hi1) (local.get $sv))))
        ;; 1 / sqrt(((x*x + y*y) + z*z) + w*w)
        (local.set $sv (f64x2.mul (local.get $lo0) (local.get $lo0)))
        (local.set $q (f64x2.mul (local.get $hi0) (local.get $hi0)))
        (local.set $sv (f64x2.splat (f64.div (f64.const 1) (f64.sqrt (f64.add (f64.add (f64.add
          (f64x2.extract_lane 0 (local.get $sv)) (f64x2.extract_lane 1 (local.get $sv)))
          (f64x2.extract_lane 0 (local.get $q))) (f64x2.extract_lane 1 (local.get $q)))))))
        (v128.store (i32.add (local.get $outR) (i32.shl (local.get $j) (i32.const 4)))
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
            (f32x4.demote_f64x2_zero (f64x2.mul (local.get $lo0) (local.get $sv)))
            (f32x4.demote_f64x2_zero (f64x2.mul (local.get $hi0) (local.get $sv)))))
        (if (local.get $tb)
          (then
            ;; t = t0*b + t1*a (the unflipped a), x y as one pair, z alone
            (local.set $lo0 (v128.load (i32.add (local.get $t0) (i32.mul (local.get $c) (i32.const 12)))))
            (local.set $lo1 (v128.load (i32.add (local.get $t1) (i32.mul (local.get $c) (i32.const 12)))))
            (local.set $c (i32.add (local.get $outT) (i32.mul (local.get $j) (i32.const 12))))
            (v128.store64_lane 0 (local.get $c) (f32x4.demote_f64x2_zero (f64x2.add
              (f64x2.mul (f64x2.promote_low_f32x4 (local.get $lo0)) (local.get $bv))
              (f64x2.mul (f64x2.promote_low_f32x4 (local.get $lo1)) (local.get $av)))))
            (f32.store offset=8 (local.get $c) (f32.demote_f64 (f64.add
              (f64.mul (f64.promote_f32 (f32x4.extract_lane 2 (local.get $lo0))) (f64x2.extract_lane 0 (local.get $bv)))
              (f64.mul (f64.promote_f32 (f32x4.extract_lane 2 (local.get $lo1))) (local.get $a)))))))
        (local.set $e (i32.add (local.get $e) (i32.const 8)))
        (br_if $ch (i32.lt_u (local.get $e) (local.get $end))))))

  ;; computeWorldMatrices then computeSkinningMatrices, two joints at a time: lane 0 of every
  ;; f64x2 is one joint, lane 1 the other (the skeleton lists the pairs so that both parents
  ;; are done before a pair: see wasm-clip-skin.ts; a lone joint is paired with itself, roots
  ;; only with roots). Per joint: the local matrix L (m4FromTR, each element rounded to
  ;; float32 as JS's scratch matrix holds it), the world matrix W = W[parent] * L (or L at a
  ;; root), then S = W * inverseBind (m4MultiplyAffine twice), every element in JS's order.
  ;; $lRK is L's row R column K; $t0..$t2 its translation; $pRI the parent's row R column I;
  ;; $mRK W's, rounded to float32 as stored. The skeleton holds the inverse bind matrices as
  ;; f64x2 pairs, rows 0-2 of each column, in pair order.
  (func (export "skin") (param $skel i32) (param $r i32) (param $t i32) (param $world i32) (param $skin i32)
    (local $n i32) (local $e i32) (local $ib i32) (local $j i32) (local $j2 i32) (local $pa i32) (local $pb i32)
    (local $x v128) (local $y v128) (local $z v128) (local $w v128) (local $x2 v128)
    (local $y2 v128) (local $z2 v128) (local $xx v128) (local $xy v128) (local $xz v128)
    (local $yy v128) (local $yz v128) (local $zz v128) (local $wx v128) (local $wy v128)
    (local $wz v128) (local $l00 v128) (local $l10 v128) (local $l20 v128) (local $l01 v128)
    (local $l11 v128) (local $l21 v128) (local $l02 v128) (local $l12 v128) (local $l22 v128)
    (local $t0 v128) (local $t1 v128) (local $t2 v128) (local $p00 v128) (local $p10 v128)
    (local $p20 v128) (local $p01 v128) (local $p11 v128) (local $p21 v128) (local $p02 v128)
    (local $p12 v128) (local $p22 v128) (local $p03 v128) (local $p13 v128) (local $p23 v128)
    (local $m00 v128) (local $m10 v128) (local $m20 v128) (local $m01 v128) (local $m11 v128)
    (local $m21 v128) (local $m02 v128) (local $m12 v128) (local $m22 v128) (local $m03 v128)
    (local $m13 v128) (local $m23 v128) (local $b0 v128) (local $b1 v128) (local $b2 v128)
    (local $u v128) (local $q v128) (local $v v128) (local $one v128)
    (local.set $n (i32.load (local.get $skel)))
    (local.set $ib (i32.load offset=4 (local.get $skel)))
    (local.set $e (i32.add (local.get $skel) (i32.const 16)))
    (local.set $one (v128.const f64x2 1 1))
    (block $done
      (br_if $done (i32.eqz (local.get $n)))
      (loop $pair
        (local.set $j (i32.load (local.get $e)))
        (local.set $j2 (i32.load offset=4 (local.get $e)))
        ;; the two rotations, transposed: $x = (x of j, x of j2), ...
        (local.set $u (v128.load (i32.add (local.get $r) (i32.shl (local.get $j) (i32.const 4)))))
        (local.set $q (v128.load (i32.add (local.get $r) (i32.shl (local.get $j2) (i32.const 4)))))
        (local.set $x (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $q)))
        (local.set $z (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $q)))
        (local.set $y (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $x)))))
        (local.set $x (f64x2.promote_low_f32x4 (local.get $x)))
        (local.set $w (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $z)))))
        (local.set $z (f64x2.promote_low_f32x4 (local.get $z)))
        ;; m4FromTR, in its order
        (local.set $x2 (f64x2.add (local.get $x) (local.get $x)))
        (local.set $y2 (f64x2.add (local.get $y) (local.get $y)))
        (local.set $z2 (f64x2.add (local.get $z) (local.get $z)))
        (local.set $xx (f64x2.mul (local.get $x) (local.get $x2)))
        (local.set $xy (f64x2.mul (local.get $x) (local.get $y2)))
        (local.set $xz (f64x2.mul (local.get $x) (local.get $z2)))
        (local.set $yy (f64x2.mul (local.get $y) (local.get $y2)))
        (local.set $yz (f64x2.mul (local.get $y) (local.get $z2)))
        (local.set $zz (f64x2.mul (local.get $z) (local.get $z2)))
        (local.set $wx (f64x2.mul (local.get $w) (local.get $x2)))
        (local.set $wy (f64x2.mul (local.get $w) (local.get $y2)))
        (local.set $wz (f64x2.mul (local.get $w) (local.get $z2)))
        (local.set $l00 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $one) (f64x2.add (local.get $yy) (local.get $zz))))))
        (local.set $l10 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.add (local.get $xy) (local.get $wz)))))
        (local.set $l20 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $xz) (local.get $wy)))))
        (local.set $l01 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $xy) (local.get $wz)))))
        (local.set $l11 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $one) (f64x2.add (local.get $xx) (local.get $zz))))))
        (local.set $l21 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.add (local.get $yz) (local.get $wx)))))
        (local.set $l02 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.add (local.get $xz) (local.get $wy)))))
        (local.set $l12 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $yz) (local.get $wx)))))
        (local.set $l22 (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $one) (f64x2.add (local.get $xx) (local.get $yy))))))
        ;; the translations (each pose t is padded by one float, so these loads stay inside it)
        (local.set $u (v128.load (i32.add (local.get $t) (i32.mul (local.get $j) (i32.const 12)))))
        (local.set $q (v128.load (i32.add (local.get $t) (i32.mul (local.get $j2) (i32.const 12)))))
        (local.set $t0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $q)))
        (local.set $t1 (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $t0)))))
        (local.set $t0 (f64x2.promote_low_f32x4 (local.get $t0)))
        (local.set $t2 (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $q))))
        (local.set $pa (i32.load offset=8 (local.get $e)))
        (if (i32.lt_s (local.get $pa) (i32.const 0))
          (then
            (local.set $m00 (local.get $l00))
            (local.set $m10 (local.get $l10))
            (local.set $m20 (local.get $l20))
            (local.set $m01 (local.get $l01))
            (local.set $m11 (local.get $l11))
            (local.set $m21 (local.get $l21))
            (local.set $m02 (local.get $l02))
            (local.set $m12 (local.get $l12))
            (local.set $m22 (local.get $l22))
            (local.set $m03 (local.get $t0))
            (local.set $m13 (local.get $t1))
            (local.set $m23 (local.get $t2)))
          (else
            ;; the parents' columns, transposed
            (local.set $pa (i32.add (local.get $world) (i32.shl (local.get $pa) (i32.const 6))))
            (local.set $pb (i32.add (local.get $world) (i32.shl (i32.load offset=12 (local.get $e)) (i32.const 6))))
            (local.set $u (v128.load offset=0 (local.get $pa)))
            (local.set $q (v128.load offset=0 (local.get $pb)))
            (local.set $p00 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $q)))
            (local.set $p10 (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $p00)))))
            (local.set $p00 (f64x2.promote_low_f32x4 (local.get $p00)))
            (local.set $p20 (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $q))))
            (local.set $u (v128.load offset=16 (local.get $pa)))
            (local.set $q (v128.load offset=16 (local.get $pb)))
            (local.set $p01 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $q)))
            (local.set $p11 (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $p01)))))
            (local.set $p01 (f64x2.promote_low_f32x4 (local.get $p01)))
            (local.set $p21 (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $q))))
            (local.set $u (v128.load offset=32 (local.get $pa)))
            (local.set $q (v128.load offset=32 (local.get $pb)))
            (local.set $p02 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $q)))
            (local.set $p12 (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $p02)))))
            (local.set $p02 (f64x2.promote_low_f32x4 (local.get $p02)))
            (local.set $p22 (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $q))))
            (local.set $u (v128.load offset=48 (local.get $pa)))
            (local.set $q (v128.load offset=48 (local.get $pb)))
            (local.set $p03 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $q)))
            (local.set $p13 (f64x2.promote_low_f32x4 (f64x2.splat (f64x2.extract_lane 1 (local.get $p03)))))
            (local.set $p03 (f64x2.promote_low_f32x4 (local.get $p03)))
            (local.set $p23 (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $q))))
            ;; W = W[parent] * L
            (local.set $m00 (f64x2.add (f64x2.add (f64x2.mul (local.get $p00) (local.get $l00)) (f64x2.mul (local.get $p01) (local.get $l10))) (f64x2.mul (local.get $p02) (local.get $l20))))
            (local.set $m10 (f64x2.add (f64x2.add (f64x2.mul (local.get $p10) (local.get $l00)) (f64x2.mul (local.get $p11) (local.get $l10))) (f64x2.mul (local.get $p12) (local.get $l20))))
            (local.set $m20 (f64x2.add (f64x2.add (f64x2.mul (local.get $p20) (local.get $l00)) (f64x2.mul (local.get $p21) (local.get $l10))) (f64x2.mul (local.get $p22) (local.get $l20))))
            (local.set $m01 (f64x2.add (f64x2.add (f64x2.mul (local.get $p00) (local.get $l01)) (f64x2.mul (local.get $p01) (local.get $l11))) (f64x2.mul (local.get $p02) (local.get $l21))))
            (local.set $m11 (f64x2.add (f64x2.add (f64x2.mul (local.get $p10) (local.get $l01)) (f64x2.mul (local.get $p11) (local.get $l11))) (f64x2.mul (local.get $p12) (local.get $l21))))
            (local.set $m21 (f64x2.add (f64x2.add (f64x2.mul (local.get $p20) (local.get $l01)) (f64x2.mul (local.get $p21) (local.get $l11))) (f64x2.mul (local.get $p22) (local.get $l21))))
            (local.set $m02 (f64x2.add (f64x2.add (f64x2.mul (local.get $p00) (local.get $l02)) (f64x2.mul (local.get $p01) (local.get $l12))) (f64x2.mul (local.get $p02) (local.get $l22))))
            (local.set $m12 (f64x2.add (f64x2.add (f64x2.mul (local.get $p10) (local.get $l02)) (f64x2.mul (local.get $p11) (local.get $l12))) (f64x2.mul (local.get $p12) (local.get $l22))))
            (local.set $m22 (f64x2.add (f64x2.add (f64x2.mul (local.get $p20) (local.get $l02)) (f64x2.mul (local.get $p21) (local.get $l12))) (f64x2.mul (local.get $p22) (local.get $l22))))
            (local.set $m03 (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (local.get $p00) (local.get $t0)) (f64x2.mul (local.get $p01) (local.get $t1))) (f64x2.mul (local.get $p02) (local.get $t2))) (local.get $p03)))
            (local.set $m13 (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (local.get $p10) (local.get $t0)) (f64x2.mul (local.get $p11) (local.get $t1))) (f64x2.mul (local.get $p12) (local.get $t2))) (local.get $p13)))
            (local.set $m23 (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (local.get $p20) (local.get $t0)) (f64x2.mul (local.get $p21) (local.get $t1))) (f64x2.mul (local.get $p22) (local.get $t2))) (local.get $p23)))))
        ;; W rounded to float32: the float32 pairs go to the store table at 256 (see below),
        ;; the rounded float64 pairs stay for S
        (local.set $m00 (f32x4.demote_f64x2_zero (local.get $m00)))
        (v128.store64_lane offset=256 0 (i32.const 0) (local.get $m00))
        (local.set $m00 (f64x2.promote_low_f32x4 (local.get $m00)))
        (local.set $m10 (f32x4.demote_f64x2_zero (local.get $m10)))
        (v128.store64_lane offset=264 0 (i32.const 0) (local.get $m10))
        (local.set $m10 (f64x2.promote_low_f32x4 (local.get $m10)))
        (local.set $m20 (f32x4.demote_f64x2_zero (local.get $m20)))
        (v128.store offset=272 (i32.const 0) (local.get $m20))
        (local.set $m20 (f64x2.promote_low_f32x4 (local.get $m20)))
        (local.set $m01 (f32x4.demote_f64x2_zero (local.get $m01)))
        (v128.store64_lane offset=288 0 (i32.const 0) (local.get $m01))
        (local.set $m01 (f64x2.promote_low_f32x4 (local.get $m01)))
        (local.set $m11 (f32x4.demote_f64x2_zero (local.get $m11)))
        (v128.store64_lane offset=296 0 (i32.const 0) (local.get $m11))
        (local.set $m11 (f64x2.promote_low_f32x4 (local.get $m11)))
        (local.set $m21 (f32x4.demote_f64x2_zero (local.get $m21)))
        (v128.store offset=304 (i32.const 0) (local.get $m21))
        (local.set $m21 (f64x2.promote_low_f32x4 (local.get $m21)))
        (local.set $m02 (f32x4.demote_f64x2_zero (local.get $m02)))
        (v128.store64_lane offset=320 0 (i32.const 0) (local.get $m02))
        (local.set $m02 (f64x2.promote_low_f32x4 (local.get $m02)))
        (local.set $m12 (f32x4.demote_f64x2_zero (local.get $m12)))
        (v128.store64_lane offset=328 0 (i32.const 0) (local.get $m12))
        (local.set $m12 (f64x2.promote_low_f32x4 (local.get $m12)))
        (local.set $m22 (f32x4.demote_f64x2_zero (local.get $m22)))
        (v128.store offset=336 (i32.const 0) (local.get $m22))
        (local.set $m22 (f64x2.promote_low_f32x4 (local.get $m22)))
        (local.set $m03 (f32x4.demote_f64x2_zero (local.get $m03)))
        (v128.store64_lane offset=352 0 (i32.const 0) (local.get $m03))
        (local.set $m03 (f64x2.promote_low_f32x4 (local.get $m03)))
        (local.set $m13 (f32x4.demote_f64x2_zero (local.get $m13)))
        (v128.store64_lane offset=360 0 (i32.const 0) (local.get $m13))
        (local.set $m13 (f64x2.promote_low_f32x4 (local.get $m13)))
        (local.set $m23 (f32x4.demote_f64x2_zero (local.get $m23)))
        (v128.store offset=368 (i32.const 0) (f32x4.replace_lane 3 (f32x4.replace_lane 2 (local.get $m23) (f32.const 1)) (f32.const 1)))
        (local.set $m23 (f64x2.promote_low_f32x4 (local.get $m23)))
        ;; S = W * inverseBind
        (local.set $b0 (v128.load offset=0 (local.get $ib)))
        (local.set $b1 (v128.load offset=16 (local.get $ib)))
        (local.set $b2 (v128.load offset=32 (local.get $ib)))
        (v128.store64_lane offset=384 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m00) (local.get $b0)) (f64x2.mul (local.get $m01) (local.get $b1))) (f64x2.mul (local.get $m02) (local.get $b2)))))
        (v128.store64_lane offset=392 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m10) (local.get $b0)) (f64x2.mul (local.get $m11) (local.get $b1))) (f64x2.mul (local.get $m12) (local.get $b2)))))
        (v128.store offset=400 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m20) (local.get $b0)) (f64x2.mul (local.get $m21) (local.get $b1))) (f64x2.mul (local.get $m22) (local.get $b2)))))
        (local.set $b0 (v128.load offset=48 (local.get $ib)))
        (local.set $b1 (v128.load offset=64 (local.get $ib)))
        (local.set $b2 (v128.load offset=80 (local.get $ib)))
        (v128.store64_lane offset=416 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m00) (local.get $b0)) (f64x2.mul (local.get $m01) (local.get $b1))) (f64x2.mul (local.get $m02) (local.get $b2)))))
        (v128.store64_lane offset=424 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m10) (local.get $b0)) (f64x2.mul (local.get $m11) (local.get $b1))) (f64x2.mul (local.get $m12) (local.get $b2)))))
        (v128.store offset=432 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m20) (local.get $b0)) (f64x2.mul (local.get $m21) (local.get $b1))) (f64x2.mul (local.get $m22) (local.get $b2)))))
        (local.set $b0 (v128.load offset=96 (local.get $ib)))
        (local.set $b1 (v128.load offset=112 (local.get $ib)))
        (local.set $b2 (v128.load offset=128 (local.get $ib)))
        (v128.store64_lane offset=448 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m00) (local.get $b0)) (f64x2.mul (local.get $m01) (local.get $b1))) (f64x2.mul (local.get $m02) (local.get $b2)))))
        (v128.store64_lane offset=456 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m10) (local.get $b0)) (f64x2.mul (local.get $m11) (local.get $b1))) (f64x2.mul (local.get $m12) (local.get $b2)))))
        (v128.store offset=464 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.mul (local.get $m20) (local.get $b0)) (f64x2.mul (local.get $m21) (local.get $b1))) (f64x2.mul (local.get $m22) (local.get $b2)))))
        (local.set $b0 (v128.load offset=144 (local.get $ib)))
        (local.set $b1 (v128.load offset=160 (local.get $ib)))
        (local.set $b2 (v128.load offset=176 (local.get $ib)))
        (v128.store64_lane offset=480 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (local.get $m00) (local.get $b0)) (f64x2.mul (local.get $m01) (local.get $b1))) (f64x2.mul (local.get $m02) (local.get $b2))) (local.get $m03))))
        (v128.store64_lane offset=488 0 (i32.const 0) (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (local.get $m10) (local.get $b0)) (f64x2.mul (local.get $m11) (local.get $b1))) (f64x2.mul (local.get $m12) (local.get $b2))) (local.get $m13))))
        (v128.store offset=496 (i32.const 0) (f32x4.replace_lane 3 (f32x4.replace_lane 2 (f32x4.demote_f64x2_zero (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (local.get $m20) (local.get $b0)) (f64x2.mul (local.get $m21) (local.get $b1))) (f64x2.mul (local.get $m22) (local.get $b2))) (local.get $m23))) (f32.const 1)) (f32.const 1)))
        ;; the store table at 256: per column (W's four, then S's), rows 0 1 2 as float32
        ;; pairs (joint, joint2) at +0 +8 +16, then the row 3 pair (0 0, or 1 1 for column 3) at
        ;; +24; transposed here into each joint's column. Rows 0 1 load alone, from the 8-byte
        ;; stores that wrote them, so that the loads take their data straight from the store buffer.
        (local.set $j (i32.shl (local.get $j) (i32.const 6)))
        (local.set $j2 (i32.shl (local.get $j2) (i32.const 6)))
        (local.set $pa (i32.const 0))
        (loop $col
          (local.set $u (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (v128.load64_zero offset=256 (local.get $pa)) (v128.load64_zero offset=264 (local.get $pa))))
          (local.set $q (v128.load offset=272 (local.get $pa)))
          (local.set $pb (i32.add (select (local.get $skin) (local.get $world) (i32.ge_u (local.get $pa) (i32.const 128)))
            (i32.and (i32.shr_u (local.get $pa) (i32.const 1)) (i32.const 48))))
          (v128.store (i32.add (local.get $pb) (local.get $j)) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 24 25 26 27 (local.get $u) (local.get $q)))
          (v128.store (i32.add (local.get $pb) (local.get $j2)) (i8x16.shuffle 8 9 10 11 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $u) (local.get $q)))
          (local.set $pa (i32.add (local.get $pa) (i32.const 32)))
          (br_if $col (i32.lt_u (local.get $pa) (i32.const 256))))
        (local.set $ib (i32.add (local.get $ib) (i32.const 192)))
        (local.set $e (i32.add (local.get $e) (i32.const 16)))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (br_if $pair (local.get $n))))))
