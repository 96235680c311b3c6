// Body of the cost kernel (cost_kernel.hpp), included inside an anonymous namespace by
// each variant's translation unit after it defines its lane type V:
//   V::kWidth lanes; V::D values, V::M masks; load/store/set1/iota, add/sub/mul/div/sqrt/
//   neg, minv(a, b) = a < b ? a : b and maxv(a, b) = a > b ? a : b lane-wise, lt/le/gt/ngt
//   (ngt: !(a > b)), mand/mor/mandnot(a, b) = !a & b, sel(m, a, b) = m ? b : a, bits(m).
// Nothing from the standard library: in the AVX unit every function here is compiled for
// AVX and must stay internal (a shared inline function compiled for AVX could be the copy
// the linker keeps for every caller).
//
// Per lane, interval j (samples j-1, j) goes through the same operations in the same
// order as the scalar loop of Sbmpc::evaluate_reference; the reductions (max of the cost
// terms, min of the CPA) are order independent, the nominal CPA keeps its first minimum
// (see below).

template <class V>
[[gnu::always_inline]] inline void obstacle_cost_impl(const ObstacleIn& in, BranchAcc& acc) {
  using D = typename V::D;
  using M = typename V::M;
  constexpr size_t W = V::kWidth;
  const double kInf = __builtin_inf();
  const D zero = V::set1(0.0), one = V::set1(1.0), inf = V::set1(kInf);
  const D lane = V::iota(0.0);
  D total = zero, colregs = zero, trans = zero, cpa_all = inf, nom = inf, tnom = zero;
  const size_t last = in.n - 1;  // intervals 1 .. last
  const size_t nblk = box_blocks(in.n);
  for (int b = 0; b < in.branches; ++b) {
    const Branch& br = in.branch[b];
    const bool nominal = b == in.nominal;
    // W intervals j .. j+W-1 (those up to `last`).
    auto intervals = [&](size_t j) __attribute__((always_inline)) {
      const D dclose2 = V::set1(in.dclose2);
      const D r1n = V::sub(V::load(br.bn + j), V::load(in.on + j));
      const D r1e = V::sub(V::load(br.be + j), V::load(in.oe + j));
      const D r0n = V::sub(V::load(br.bn + j - 1), V::load(in.on + j - 1));
      const D r0e = V::sub(V::load(br.be + j - 1), V::load(in.oe + j - 1));
      const D d1sq = V::add(V::mul(r1n, r1n), V::mul(r1e, r1e));
      const M valid =
          j + W - 1 <= last ? V::lt(zero, one) : V::lt(lane, V::set1(double(last - j + 1)));
      M need = valid;
      if (br.cull) {
        const D d0sq = V::add(V::mul(r0n, r0n), V::mul(r0e, r0e));
        need = V::mand(valid, V::mor(V::ngt(d1sq, dclose2), V::ngt(d0sq, dclose2)));
        if (!V::bits(need)) return;
      }
      // Closest point inside the interval (relative motion is linear between samples).
      const D dn = V::sub(r1n, r0n), de = V::sub(r1e, r0e);
      const D l2 = V::add(V::mul(dn, dn), V::mul(de, de));
      const D x = V::div(V::neg(V::add(V::mul(r0n, dn), V::mul(r0e, de))), l2);
      // std::clamp(x, 0, 1): x < 0 ? 0 : (1 < x ? 1 : x); s = 0 unless l2 > 0.
      const D xc = V::sel(V::lt(x, zero), V::sel(V::lt(one, x), x, one), zero);
      const D s = V::sel(V::gt(l2, zero), zero, xc);
      const D mn = V::add(r0n, V::mul(s, dn)), me = V::add(r0e, V::mul(s, de));
      const D dmin = V::sel(need, inf, V::add(V::mul(mn, mn), V::mul(me, me)));
      cpa_all = V::minv(dmin, cpa_all);
      if (nominal) {
        // Per lane the first strict minimum; the time of a lane's sample grows with j, so
        // among lanes with the same minimum the smallest time is the first one's.
        const M better = V::lt(dmin, nom);
        nom = V::sel(better, nom, dmin);
        const D jm1 = V::add(lane, V::set1(double(j - 1)));
        tnom = V::sel(better, tnom, V::mul(V::add(jm1, s), V::set1(in.ts)));
      }
      D mu = zero, tau = zero;
      if (in.rules) {
        const M near = V::mand(valid, V::lt(d1sq, dclose2));
        if (V::bits(near)) {
          const D r = V::sqrt(d1sq);
          const D odn = V::load(in.odn + j), ode = V::load(in.ode + j);
          const D along = V::add(V::mul(odn, r1n), V::mul(ode, r1e));
          const D side = V::sub(V::mul(odn, r1e), V::mul(ode, r1n));
          const M sb = V::gt(side, zero);
          M viol = V::lt(zero, zero);  // all false
          if (br.moving) {
            const D vdot = V::add(V::mul(odn, V::set1(br.vn)), V::mul(ode, V::set1(br.ve)));
            const M ahead = V::gt(along, V::mul(V::set1(in.cos_ah), r));
            const M ho = V::mand(ahead, V::lt(vdot, V::set1(br.ho_thr)));
            const M cr = V::mand(V::lt(vdot, V::set1(br.cr_thr)),
                                 V::gt(along, V::mul(V::set1(in.cos_abaft), r)));
            const M ot = V::mand(V::gt(vdot, V::set1(br.ot_thr)),
                                 V::lt(V::load(in.osp + j), V::set1(br.sp)));
            viol = V::mand(sb, V::mor(ho, V::mandnot(ot, cr)));
          }
          mu = V::sel(V::mand(near, viol), zero, V::set1(in.mu));
          if (in.trans_mode == kStarboard)
            tau = V::sel(V::mand(near, sb), zero, V::set1(in.tau));
          else if (in.trans_mode == kPort)
            tau = V::sel(V::mandnot(sb, near), zero, V::set1(in.tau));
        }
      }
      colregs = V::maxv(mu, colregs);
      trans = V::maxv(tau, trans);
      // h = c + mu + tau; c = 0 outside d_safe_i, and 0 + mu = mu.
      const M coll = V::mand(need, V::le(dmin, V::set1(in.d_safe_sq)));
      const D h = V::add(mu, tau);
      if (V::bits(coll)) {
        double cs[W], cl2[W], cd[W], cmu[W], ctau[W];
        V::store(cs, s);
        V::store(cl2, l2);
        V::store(cd, dmin);
        V::store(cmu, mu);
        V::store(ctau, tau);
        const int cb = V::bits(coll);
        for (size_t l = 0; l < W; ++l)
          if (cb & (1 << l))
            in.collision(in.ctx, acc, j + l, cs[l], cl2[l], cd[l], cmu[l], ctau[l]);
        total = V::maxv(V::sel(coll, h, zero), total);
      } else {
        total = V::maxv(h, total);
      }
    };
    for (size_t w0 = 0; w0 < nblk; w0 += W) {
      // Blocks w0 .. w0+W-1 that exist.
      unsigned cand = nblk - w0 >= W ? (1u << W) - 1 : (1u << (nblk - w0)) - 1;
      if (br.cull) {
        // Distance between the boxes of W blocks; not beyond sqrt(box_thr): evaluate.
        const D dx = V::maxv(V::maxv(V::sub(V::load(in.olo_n + w0), V::load(br.hi_n + w0)),
                                     V::sub(V::load(br.lo_n + w0), V::load(in.ohi_n + w0))),
                             zero);
        const D dy = V::maxv(V::maxv(V::sub(V::load(in.olo_e + w0), V::load(br.hi_e + w0)),
                                     V::sub(V::load(br.lo_e + w0), V::load(in.ohi_e + w0))),
                             zero);
        cand &=
            unsigned(V::bits(V::ngt(V::add(V::mul(dx, dx), V::mul(dy, dy)), V::set1(in.box_thr))));
      }
      while (cand) {
        const size_t l = size_t(__builtin_ctz(cand));
        cand &= cand - 1;
        const size_t j0 = kBoxIntervals * (w0 + l) + 1;
        for (size_t j = j0; j < j0 + kBoxIntervals && j <= last; j += W) intervals(j);
      }
    }
  }
  double t[W], cr[W], tr[W], ca[W], nm[W], tn[W];
  V::store(t, total);
  V::store(cr, colregs);
  V::store(tr, trans);
  V::store(ca, cpa_all);
  V::store(nm, nom);
  V::store(tn, tnom);
  for (size_t l = 0; l < W; ++l) {
    if (t[l] > acc.total) acc.total = t[l];
    if (cr[l] > acc.colregs) acc.colregs = cr[l];
    if (tr[l] > acc.trans) acc.trans = tr[l];
    if (ca[l] < acc.cpa_all_sq) acc.cpa_all_sq = ca[l];
  }
  if (in.nominal >= 0 && in.nominal < in.branches) {
    double best = kInf, when = 0;
    for (size_t l = 0; l < W; ++l)
      if (nm[l] < best || (nm[l] == best && tn[l] < when)) {
        best = nm[l];
        when = tn[l];
      }
    if (best < acc.cpa_nom_sq) {
      acc.cpa_nom_sq = best;
      acc.tcpa_nom = when;
    }
  }
}
