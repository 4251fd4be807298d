;; The additive pass of the n-way pose blend (src/core/pose/blend.ts: restUnowned, then
;; applyAdditive per additive input), WebAssembly SIMD. A second module beside blend.wat, which
;; is too close to the 4096 bytes under which Chrome compiles a module synchronously on the main
;; thread to take it; both import the arena's one memory (src/core/pose/wasm/wasm-pose-arena.ts).
;; Assembled by scripts/build-wasm.mjs into additive-wasm-bytes.ts; keep it under 4 KB too.
;;
;; Bit for bit with the JS, as blend.wat's kernels are: float64 throughout, the JS operations in
;; the JS order per value (a + b and a * b commute exactly, so only the grouping has to match), a
;; float32 store wherever JS stores into a Float32Array. Two joints go at a time, one in each lane
;; of every f64x2, so the math is lane-wise scalar code with no shuffles; the shuffles only
;; transpose the two joints' quaternions in and out.
;;
;; Memory (imported; see blend.wat for the rest):
;;   [0, 4096)  per-call table, written by the arena just before each call: per input i, 16 bytes
;;              at 16*i: +0 i32 byte offset of the input's r, +4 i32 of its t, +8 f64 weight
;;              (min(w, 1), or 0 when the input is skipped: w not > 0). The same slots as
;;              blendLinear's: these are the additive inputs', those the others'.
;;   A bound additive layout:
;;              +0 i32 U, the joints only additive inputs own, +4 i32 A, the additive inputs;
;;              from +16: U i32 joint indices, ascending; then A blocks in input order, each
;;              +0 i32 16*i (the input's slot), +4 i32 pair count P, then P pairs of i32 joints
;;              (its contribution list, ascending, two by two; an odd last joint with itself)
;;   A bound rest pose: r f32[4n] (16-byte aligned) and t f32[3n + 1], the skeleton's restR and
;;              restT (t padded by one float so that a v128 load at the last joint stays inside).
(module
  (import "env" "memory" (memory 1))
  (func (export "additive")
    (param $outR i32) (param $outT i32) (param $lay i32) (param $restR i32) (param $restT i32)
    (local $p i32) (local $end i32) (local $n i32) (local $slot i32) (local $inR i32) (local $inT i32)
    (local $a i32) (local $b i32) (local $at i32) (local $bt i32)
    (local $w f64) (local $h f64)
    (local $wv v128) (local $hv v128) (local $kv v128) (local $u v128) (local $v v128) (local $c v128)
    (local $ax v128) (local $ay v128) (local $az v128) (local $aw v128)
    (local $bx v128) (local $by v128) (local $bz v128) (local $bw v128)
    (local $dx v128) (local $dy v128) (local $dz v128) (local $dw v128)
    (local.set $n (i32.load offset=4 (local.get $lay)))
    (local.set $p (i32.add (local.get $lay) (i32.const 16)))
    (local.set $end (i32.add (local.get $p) (i32.shl (i32.load (local.get $lay)) (i32.const 2))))
    ;; restUnowned: joints no non-additive input owns start from rest, else the layer compounds
    ;; from call to call (JS resets them once per additive input; the value is the same)
    (block $rested
      (br_if $rested (i32.ge_u (local.get $p) (local.get $end)))
      (loop $rest
        (local.set $a (i32.load (local.get $p)))
        (v128.store (i32.add (local.get $outR) (i32.shl (local.get $a) (i32.const 4)))
          (v128.load (i32.add (local.get $restR) (i32.shl (local.get $a) (i32.const 4)))))
        (local.set $a (i32.mul (local.get $a) (i32.const 12)))
        (local.set $u (v128.load (i32.add (local.get $restT) (local.get $a))))
        (v128.store64_lane 0 (i32.add (local.get $outT) (local.get $a)) (local.get $u))
        (f32.store offset=8 (i32.add (local.get $outT) (local.get $a)) (f32x4.extract_lane 2 (local.get $u)))
        (local.set $p (i32.add (local.get $p) (i32.const 4)))
        (br_if $rest (i32.lt_u (local.get $p) (local.get $end)))))
    ;; applyAdditive, input by input ($p is at the first input block)
    (block $done
      (br_if $done (i32.eqz (local.get $n)))
      (loop $input
        (local.set $slot (i32.load (local.get $p)))
        (local.set $end (i32.add (i32.add (local.get $p) (i32.const 8))
          (i32.shl (i32.load offset=4 (local.get $p)) (i32.const 3))))
        (local.set $p (i32.add (local.get $p) (i32.const 8)))
        (local.set $w (f64.load offset=8 (local.get $slot)))
        (if (i32.and (f64.gt (local.get $w) (f64.const 0)) (i32.lt_u (local.get $p) (local.get $end)))
          (then
            (local.set $inR (i32.load (local.get $slot)))
            (local.set $inT (i32.load offset=4 (local.get $slot)))
            ;; wt = w + ((w*h)*(w - 1)) * ((ca*h)*h + cb) with h = w - 0.5: the first factor is
            ;; the same for every joint
            (local.set $h (f64.sub (local.get $w) (f64.const 0.5)))
            (local.set $wv (f64x2.splat (local.get $w)))
            (local.set $hv (f64x2.splat (local.get $h)))
            (local.set $kv (f64x2.splat (f64.mul (f64.mul (local.get $w) (local.get $h))
              (f64.sub (local.get $w) (f64.const 1)))))
            (loop $pair
              (local.set $a (i32.load (local.get $p)))
              (local.set $b (i32.load offset=4 (local.get $p)))
              ;; t += w * (input.t - rest.t): per joint x y as one pair, z (and a spare lane) as
              ;; another; both joints are loaded before either is stored, so a joint paired
              ;; with itself is written twice with the same value
              (local.set $at (i32.mul (local.get $a) (i32.const 12)))
              (local.set $bt (i32.mul (local.get $b) (i32.const 12)))
              (local.set $u (v128.load (i32.add (local.get $outT) (local.get $at))))
              (local.set $v (v128.load (i32.add (local.get $inT) (local.get $at))))
              (local.set $c (v128.load (i32.add (local.get $restT) (local.get $at))))
              (local.set $ax (f32x4.demote_f64x2_zero (f64x2.add (f64x2.promote_low_f32x4 (local.get $u))
                (f64x2.mul (local.get $wv) (f64x2.sub (f64x2.promote_low_f32x4 (local.get $v))
                  (f64x2.promote_low_f32x4 (local.get $c)))))))
              (local.set $ay (f32x4.demote_f64x2_zero (f64x2.add
                (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $u) (local.get $u)))
                (f64x2.mul (local.get $wv) (f64x2.sub
                  (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $v) (local.get $v)))
                  (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))))))
              (local.set $u (v128.load (i32.add (local.get $outT) (local.get $bt))))
              (local.set $v (v128.load (i32.add (local.get $inT) (local.get $bt))))
              (local.set $c (v128.load (i32.add (local.get $restT) (local.get $bt))))
              (local.set $bx (f32x4.demote_f64x2_zero (f64x2.add (f64x2.promote_low_f32x4 (local.get $u))
                (f64x2.mul (local.get $wv) (f64x2.sub (f64x2.promote_low_f32x4 (local.get $v))
                  (f64x2.promote_low_f32x4 (local.get $c)))))))
              (local.set $by (f32x4.demote_f64x2_zero (f64x2.add
                (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $u) (local.get $u)))
                (f64x2.mul (local.get $wv) (f64x2.sub
                  (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $v) (local.get $v)))
                  (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))))))
              (v128.store64_lane 0 (i32.add (local.get $outT) (local.get $at)) (local.get $ax))
              (f32.store offset=8 (i32.add (local.get $outT) (local.get $at)) (f32x4.extract_lane 0 (local.get $ay)))
              (v128.store64_lane 0 (i32.add (local.get $outT) (local.get $bt)) (local.get $bx))
              (f32.store offset=8 (i32.add (local.get $outT) (local.get $bt)) (f32x4.extract_lane 0 (local.get $by)))
              ;; rotations, transposed: lane 0 joint a, lane 1 joint b
              (local.set $a (i32.shl (local.get $a) (i32.const 4)))
              (local.set $b (i32.shl (local.get $b) (i32.const 4)))
              ;; a = conj(rest)
              (local.set $u (v128.load (i32.add (local.get $restR) (local.get $a))))
              (local.set $v (v128.load (i32.add (local.get $restR) (local.get $b))))
              (local.set $c (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $v)))
              (local.set $ax (f64x2.neg (f64x2.promote_low_f32x4 (local.get $c))))
              (local.set $ay (f64x2.neg (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c)))))
              (local.set $c (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $v)))
              (local.set $az (f64x2.neg (f64x2.promote_low_f32x4 (local.get $c))))
              (local.set $aw (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))
              ;; b = the input
              (local.set $u (v128.load (i32.add (local.get $inR) (local.get $a))))
              (local.set $v (v128.load (i32.add (local.get $inR) (local.get $b))))
              (local.set $c (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $v)))
              (local.set $bx (f64x2.promote_low_f32x4 (local.get $c)))
              (local.set $by (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))
              (local.set $c (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $v)))
              (local.set $bz (f64x2.promote_low_f32x4 (local.get $c)))
              (local.set $bw (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))
              ;; delta = a * b, each component ((p + q) + r) - s as JS groups it
              (local.set $dx (f64x2.sub (f64x2.add (f64x2.add
                (f64x2.mul (local.get $ax) (local.get $bw)) (f64x2.mul (local.get $aw) (local.get $bx)))
                (f64x2.mul (local.get $ay) (local.get $bz))) (f64x2.mul (local.get $az) (local.get $by))))
              (local.set $dy (f64x2.sub (f64x2.add (f64x2.add
                (f64x2.mul (local.get $ay) (local.get $bw)) (f64x2.mul (local.get $aw) (local.get $by)))
                (f64x2.mul (local.get $az) (local.get $bx))) (f64x2.mul (local.get $ax) (local.get $bz))))
              (local.set $dz (f64x2.sub (f64x2.add (f64x2.add
                (f64x2.mul (local.get $az) (local.get $bw)) (f64x2.mul (local.get $aw) (local.get $bz)))
                (f64x2.mul (local.get $ax) (local.get $by))) (f64x2.mul (local.get $ay) (local.get $bx))))
              (local.set $dw (f64x2.sub (f64x2.sub (f64x2.sub
                (f64x2.mul (local.get $aw) (local.get $bw)) (f64x2.mul (local.get $ax) (local.get $bx)))
                (f64x2.mul (local.get $ay) (local.get $by))) (f64x2.mul (local.get $az) (local.get $bz))))
              ;; dw < 0: negate all four (flip the sign bits; -0 is not < 0, so it stays)
              (local.set $c (v128.and (f64x2.lt (local.get $dw) (v128.const f64x2 0 0)) (v128.const f64x2 -0 -0)))
              (local.set $dx (v128.xor (local.get $dx) (local.get $c)))
              (local.set $dy (v128.xor (local.get $dy) (local.get $c)))
              (local.set $dz (v128.xor (local.get $dz) (local.get $c)))
              (local.set $dw (v128.xor (local.get $dw) (local.get $c)))
              ;; Kapoulkine's corrected nlerp parameter, d = dw:
              ;; ca = 1.0904 + d*(-3.2452 + d*(3.55645 - d*1.43519)), cb = 0.848013 + d*(-1.06021 + d*0.215638)
              (local.set $u (f64x2.add (v128.const f64x2 1.0904 1.0904) (f64x2.mul (local.get $dw)
                (f64x2.add (v128.const f64x2 -3.2452 -3.2452) (f64x2.mul (local.get $dw)
                  (f64x2.sub (v128.const f64x2 3.55645 3.55645)
                    (f64x2.mul (local.get $dw) (v128.const f64x2 1.43519 1.43519))))))))
              (local.set $v (f64x2.add (v128.const f64x2 0.848013 0.848013) (f64x2.mul (local.get $dw)
                (f64x2.add (v128.const f64x2 -1.06021 -1.06021)
                  (f64x2.mul (local.get $dw) (v128.const f64x2 0.215638 0.215638))))))
              (local.set $c (f64x2.add (local.get $wv) (f64x2.mul (local.get $kv)
                (f64x2.add (f64x2.mul (f64x2.mul (local.get $u) (local.get $hv)) (local.get $hv)) (local.get $v)))))
              ;; delta^w ~ (delta.xyz * wt, (1 - wt) + wt * delta.w), normalized after the product
              (local.set $dx (f64x2.mul (local.get $dx) (local.get $c)))
              (local.set $dy (f64x2.mul (local.get $dy) (local.get $c)))
              (local.set $dz (f64x2.mul (local.get $dz) (local.get $c)))
              (local.set $dw (f64x2.add (f64x2.sub (v128.const f64x2 1 1) (local.get $c))
                (f64x2.mul (local.get $c) (local.get $dw))))
              ;; o = the output so far
              (local.set $u (v128.load (i32.add (local.get $outR) (local.get $a))))
              (local.set $v (v128.load (i32.add (local.get $outR) (local.get $b))))
              (local.set $c (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $u) (local.get $v)))
              (local.set $ax (f64x2.promote_low_f32x4 (local.get $c)))
              (local.set $ay (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))
              (local.set $c (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $u) (local.get $v)))
              (local.set $az (f64x2.promote_low_f32x4 (local.get $c)))
              (local.set $aw (f64x2.promote_low_f32x4
                (i8x16.shuffle 8 9 10 11 12 13 14 15 8 9 10 11 12 13 14 15 (local.get $c) (local.get $c))))
              ;; q = o * delta^w (the JS tmp[0..3])
              (local.set $bx (f64x2.sub (f64x2.add (f64x2.add
                (f64x2.mul (local.get $ax) (local.get $dw)) (f64x2.mul (local.get $aw) (local.get $dx)))
                (f64x2.mul (local.get $ay) (local.get $dz))) (f64x2.mul (local.get $az) (local.get $dy))))
              (local.set $by (f64x2.sub (f64x2.add (f64x2.add
                (f64x2.mul (local.get $ay) (local.get $dw)) (f64x2.mul (local.get $aw) (local.get $dy)))
                (f64x2.mul (local.get $az) (local.get $dx))) (f64x2.mul (local.get $ax) (local.get $dz))))
              (local.set $bz (f64x2.sub (f64x2.add (f64x2.add
                (f64x2.mul (local.get $az) (local.get $dw)) (f64x2.mul (local.get $aw) (local.get $dz)))
                (f64x2.mul (local.get $ax) (local.get $dy))) (f64x2.mul (local.get $ay) (local.get $dx))))
              (local.set $bw (f64x2.sub (f64x2.sub (f64x2.sub
                (f64x2.mul (local.get $aw) (local.get $dw)) (f64x2.mul (local.get $ax) (local.get $dx)))
                (f64x2.mul (local.get $ay) (local.get $dy))) (f64x2.mul (local.get $az) (local.get $dz))))
              ;; qNormalize: q / sqrt(((x*x + y*y) + z*z) + w*w), the identity where that is not > 0
              (local.set $u (f64x2.add (f64x2.add (f64x2.add
                (f64x2.mul (local.get $bx) (local.get $bx)) (f64x2.mul (local.get $by) (local.get $by)))
                (f64x2.mul (local.get $bz) (local.get $bz))) (f64x2.mul (local.get $bw) (local.get $bw))))
              (local.set $c (f64x2.gt (local.get $u) (v128.const f64x2 0 0)))
              (local.set $u (f64x2.div (v128.const f64x2 1 1) (f64x2.sqrt (local.get $u))))
              ;; back to float32, transposed: (xa ya xb yb) and (za wa zb wb), then per joint
              (local.set $v (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23
                (f32x4.demote_f64x2_zero (v128.and (f64x2.mul (local.get $bx) (local.get $u)) (local.get $c)))
                (f32x4.demote_f64x2_zero (v128.and (f64x2.mul (local.get $by) (local.get $u)) (local.get $c)))))
              (local.set $u (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23
                (f32x4.demote_f64x2_zero (v128.and (f64x2.mul (local.get $bz) (local.get $u)) (local.get $c)))
                (f32x4.demote_f64x2_zero (v128.bitselect (f64x2.mul (local.get $bw) (local.get $u))
                  (v128.const f64x2 1 1) (local.get $c)))))
              (v128.store (i32.add (local.get $outR) (local.get $a))
                (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $v) (local.get $u)))
              (v128.store (i32.add (local.get $outR) (local.get $b))
                (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $v) (local.get $u)))
              (local.set $p (i32.add (local.get $p) (i32.const 8)))
              (br_if $pair (i32.lt_u (local.get $p) (local.get $end))))))
        (local.set $p (local.get $end))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (br_if $input (local.get $n))))))
