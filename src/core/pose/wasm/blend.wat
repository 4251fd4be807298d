;; The linear pass of the n-way pose blend (src/core/pose/blend.ts), WebAssembly SIMD.
;; Assembled by scripts/build-wasm.mjs into blend-wasm-bytes.ts; keep the module under 4 KB
;; (Chrome refuses synchronous compiles above that on the main thread).
;;
;; It reproduces the JS kernel bit for bit: the JS kernel accumulates in float64, so this one
;; does too (f64x2 pairs), with the same operations in the same order per joint. The loop is
;; joint-major (per joint, over its owners in input order) where the JS loop is input-major;
;; each joint's sums see the same terms in the same order either way, and the accumulators
;; stay in registers instead of scratch memory.
;;
;; Memory (imported; sized once by the arena, never grown):
;;   [0, 4096)  per-call input table, 256 slots of 16 bytes:
;;                +0 i32 byte offset of the input's r, +4 i32 byte offset of its t,
;;                +8 f64 weight (0 when the input is skipped: weight not > 0 or infinite)
;;   elsewhere  poses (r 16-byte aligned; t padded by one float so a v128 load at the last
;;              joint stays in bounds; lane 3 of such a load is never used) and bound layouts:
;;                +0 i32 number of entries, then from +16 one entry per union joint j:
;;                +0 i32 12*j, +4 i32 16*j, +8 i32 owner count n (>= 1),
;;                +12 n u8 owner input indices (non-additive, ascending), padded to 4 bytes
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
        (br_if $joint (local.get $cnt))))))
