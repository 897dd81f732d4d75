#pragma once
// The compiled force kernels (docs/DESIGN.md "The engine"): one class template over the contact law,
// the presence of walls and of periodic axes, and the number type of the sphere–sphere
// contacts (Lanes, or FloatLanes for `[run] precision = "mixed"`, docs/DESIGN.md "Precision");
// a scene picks one instantiation at start (kernel_selection.cpp).
// Pair forces go to a per-pair array and are summed per particle in a fixed order, so the
// result is bit-identical for any thread count.
#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "dem/block_pipeline.hpp"
#include "dem/contact_law.hpp"
#include "dem/drift.hpp"
#include "dem/engine_state.hpp"

namespace tpms::dem {

// What the kernel does to each particle as soon as its force is complete, while it is in
// cache: nothing (the set-up evaluation); the closing half kick of velocity Verlet,
// v += Δt/2 F/m and ω += Δt/2 T/I; or that, the next step's opening half kick (a second
// addition, so the same bits as a second pass would give) and its drift (drift.hpp).
enum class Kick { None, Close, CloseOpenDrift };

// A force evaluation's guard findings, and the drift it made (Kick::CloseOpenDrift).
struct ForceOutcome {
  OverlapBreach breach;
  DriftWatch drift;
};

class ForceKernel {
 public:
  virtual ~ForceKernel() = default;
  // Sets force and torque of every mobile particle: contacts, walls and gravity.
  // update_history is false only for the set-up evaluation before the first step; record:
  // also store every pair's contact force (PairList::force).
  virtual ForceOutcome compute(EngineState& s, bool update_history, bool record, Kick kick) = 0;
  virtual std::string name() const = 0;
};

// The fixed list: cohesion none|SJKR with either Coulomb cap × rolling none|CDT × walls
// absent|present × periodic axes absent|present (a pair's relative position then is its
// minimum image, periodic.hpp) × precision double|mixed.
std::unique_ptr<ForceKernel> make_force_kernel(bool cohesion, CoulombCap cap, bool rolling, bool walls, bool periodic,
                                               Precision precision);

// A touching pair's geometry, formed in double whatever T: delta = x_i − x_j (plus its
// image shift), r = |delta|, overlap = (R_i + R_j) − r, and the radii, then rounded to T.
template <class T>
struct PairGeometry {
  V3<T> delta;
  T r, overlap, ri, rj;
};

// Pair: the number type of the sphere–sphere contacts, Lanes or FloatLanes.
template <class Law, bool kWalls, bool kPeriodic, class Pair>
class ContactForces final : public ForceKernel {
 public:
  std::string name() const override {
    return std::string("hertz/history") + (Law::cohesion::active ? "/sjkr" : "") +
           (Law::cohesion::cap_sees_cohesion ? "/net-cap" : "") + (Law::rolling::active ? "/cdt" : "") +
           (kWalls ? " + wall fields" : " (particles only)") + (kPeriodic ? ", periodic" : "") +
           (std::is_same_v<Pair, FloatLanes> ? ", mixed precision" : "");
  }

  ForceOutcome compute(EngineState& s, bool update, bool record, Kick kick) override {
    const int n_mobile = static_cast<int>(s.particles.mobile_count());
    const PairList& L = s.pairs;
    long long bad_pair = LLONG_MAX, bad_wall = LLONG_MAX;
    DriftWatch watch;

    pipeline_.reset(L.block_count(), L.second_side_block, L.feeder_start.data(), L.feeders.data());
// clang-format off
#pragma omp parallel num_threads(s.threads) if (n_mobile >= kParallelMin) \
    reduction(min : bad_pair, bad_wall) reduction(merge_drift : watch)
    // clang-format on
    {
      // Each pair once, from its first particle, block by block (block_pipeline.hpp): a
      // block's pairs and wall contacts, and, once its feeders (the earlier blocks with pairs
      // into it) have theirs done, the completion of its particles' forces.
      // The partial sums of a block wait for its finish in one of this thread's slots.
      thread_local BlockSums sums[BlockPipeline::kSlots];
      pipeline_.run(
          [&](int b, int slot) {
            const int lo = L.block_start[b], hi = L.block_start[b + 1];
            sums[slot].resize(hi - lo);
            pair_forces(s, b, update, record, sums[slot], bad_pair);
            if constexpr (kWalls) wall_forces(s, lo, hi, update, bad_wall);
          },
          [&](int b, int slot) {
            const int lo = L.block_start[b];
            for (int i = lo, hi = L.block_start[b + 1]; i < hi; ++i)
              complete(s, i, sums[slot].force[i - lo], sums[slot].torque[i - lo], kick, watch);
          });
      const std::size_t n_frozen = s.frozen_pairs.size();
      if (n_frozen > 0) {
        const std::size_t thread = omp_get_thread_num(), nt = omp_get_num_threads();
        frozen_pair_forces(s, n_frozen * thread / nt, n_frozen * (thread + 1) / nt);
      }
    }
    return ForceOutcome{{bad_pair == LLONG_MAX ? -1 : bad_pair, bad_wall == LLONG_MAX ? -1 : bad_wall}, watch};
  }

 private:
  BlockPipeline pipeline_;

  // Force and torque of a block's particles from the pairs within the block, before its
  // completion: small, so they stay in cache, and only the complete force goes to Particles.
  struct BlockSums {
    std::vector<Vec3> force, torque;
    void resize(int n) {  // at least one, so that an empty block's buffer has an address too
      if (static_cast<int>(force.size()) < std::max(n, 1)) force.resize(std::max(n, 1)), torque.resize(std::max(n, 1));
    }
  };

  // Particle i's force and torque: the shares of the pairs within its block (f0, t0, summed in
  // pair order), then those of its crossing pairs in pair order, its wall contacts and
  // gravity (EngineState::body_acceleration). The blocks do not depend on the thread count, nor does the order of any sum,
  // nor, so, any bit. Then the kick. Drifting i here is safe: every pair that reads x_i has
  // its first particle in this block or in one of its feeders, all done. The complete force and
  // torque are stored in Particles only where a later pass reads them: after a call's last
  // step (the next call opens with a kick from them, a checkpoint saves them) and at set-up.
  static void complete(EngineState& s, int i, const Vec3& f0, const Vec3& t0, Kick kick, DriftWatch& watch) {
    Particles& P = s.particles;
    const PairList& L = s.pairs;
    Vec3 f = f0, t = t0;
    for (int k = L.crossing_start[i]; k < L.crossing_start[i + 1]; ++k) {
      f += L.shares[k].force;
      t += L.shares[k].torque;
    }
    if constexpr (kWalls) {
      const WallContactList& W = s.wall_contacts;
      for (int k = W.row_start[i]; k < W.row_start[i + 1]; ++k) {
        f += W.force[k];
        t += W.torque[k];
      }
    }
    f += P.mass[i] * s.body_acceleration;
    if (kick != Kick::CloseOpenDrift) {
      P.force[i] = f;
      P.torque[i] = t;
    }
    if (kick == Kick::None) return;
    const double dtf = 0.5 * s.config.time_step;
    P.v[i] += dtf * P.inv_mass[i] * f;
    P.omega[i] += dtf * P.inv_inertia[i] * t;
    if (kick == Kick::CloseOpenDrift) {
      P.v[i] += dtf * P.inv_mass[i] * f;
      P.omega[i] += dtf * P.inv_inertia[i] * t;
      drift(s, i, watch);
    }
  }

  // Brings the block's particles into cache in one sequential sweep: pairs are listed from
  // their first particle forward, so the second particle of most pairs lies later in the
  // same block and would otherwise be met first by a gather, one miss at a time.
  static void prefetch_block(const Particles& P, int lo, int hi) {
    const auto sweep = [](const auto* a, int lo, int hi) {
      const double* begin = reinterpret_cast<const double*>(a + lo);
      const double* end = reinterpret_cast<const double*>(a + hi);
      double sum = 0.0;
      for (const double* c = begin; c < end; c += 8) sum += *c;
      asm volatile("" : : "x"(sum));
    };
    sweep(P.x.data(), lo, hi);
    sweep(P.v.data(), lo, hi);
    sweep(P.omega.data(), lo, hi);
    sweep(P.radius.data(), lo, hi);
    sweep(P.inv_mass.data(), lo, hi);
  }
  // Asks for block b's partners beyond it (PairList::outside_partners) all at once: the
  // position, velocity, spin, radius and inverse mass the pairs gather, and, for a mobile
  // partner, the share slots the crossing pairs write. The memory system then fetches them
  // side by side while the block's own particles are swept in.
  static void prefetch_outside(const Particles& P, const PairList& L, int b) {
    for (int k = L.outside_start[b], end = L.outside_start[b + 1]; k < end; ++k) {
      const int j = L.outside_partners[k];
      __builtin_prefetch(P.x.data() + j, 0, 2);
      __builtin_prefetch(P.v.data() + j, 0, 2);
      __builtin_prefetch(P.omega.data() + j, 0, 2);
      __builtin_prefetch(P.radius.data() + j, 0, 2);
      __builtin_prefetch(P.inv_mass.data() + j, 0, 2);
      if (L.outside_share[k] >= 0) __builtin_prefetch(L.shares.data() + L.outside_share[k], 1, 2);
    }
  }

  // The pairs of block b, of first particles [lo, hi). Sets sums' force and torque of
  // lo..hi−1 to the shares of the pairs within the block, in pair order (with periodic axes:
  // those within the box first, then those across a face, each in pair order). First the pairs are sorted
  // into touching and open ones (about a third of the listed pairs are open in a dense bed):
  // an open pair gets its history cleared (PHYSICS.md §2) and zero shares, and the touching ones
  // go through the law a Pair's lanes at a time, every lane a contact (a lane's result does not
  // depend on which pairs share its call, so neither does any bit of the run). R* and √m*
  // are computed from the two particles, not stored per pair: at the study's scale the pair
  // arrays outgrow the caches, and reading 16 bytes per pair costs more than the arithmetic.
  // Compiled for AVX-512, AVX2 and any x86-64, chosen when the program starts: the same bits
  // each way. Flattened: every call in it is inlined, so no lanes cross a call between code
  // built for different instruction sets (their ABIs differ).
  __attribute__((target_clones("avx512f", "avx2", "default"), flatten)) static void pair_forces(
      EngineState& s, int b, bool update, bool record, BlockSums& sums, long long& bad_pair) {
    Particles& P = s.particles;
    PairList& L = s.pairs;
    const int lo = L.block_start[b], hi = L.block_start[b + 1];
    const ContactConstants& c = s.law;
    const int n_mobile = static_cast<int>(P.mobile_count());
    const double dt = s.config.time_step, frac = s.config.max_overlap_fraction;
    Vec3* const force = sums.force.data() - lo;  // indexed by particle, lo ≤ i < hi
    Vec3* const torque = sums.torque.data() - lo;
    for (int i = lo; i < hi; ++i) {
      force[i].setZero();
      torque[i].setZero();
    }
    prefetch_outside(P, L, b);
    prefetch_block(P, lo, hi);
    const int n_listed = L.row_start[hi] - L.row_start[lo];
    // Touching pairs, their first particles, and (with periodic axes) the touching pairs across
    // a periodic face apart, which add their image shift (PairList::image_code).
    thread_local std::vector<int> touching, touching_first, across, across_first, open;
    touching.resize(n_listed);
    touching_first.resize(n_listed);
    open.resize(n_listed);
    if constexpr (kPeriodic) across.resize(n_listed), across_first.resize(n_listed);
    int n_touching = 0, n_across = 0, n_open = 0;
    // Row i's pairs sorted; kImages: the row has pairs across a periodic face (only rows near
    // the faces do, PairList::row_has_image), which add their shifts.
    const auto classify = [&](int i, auto images) {
      constexpr bool kImages = decltype(images)::value;
      const Vec3& xi = P.x[i];  // the same arithmetic as the lanes' below
      const double ri = P.radius[i];
      for (int p = L.row_start[i], end = L.row_start[i + 1]; p < end; ++p) {
        const int j = L.second[p];
        const Vec3& xj = P.x[j];
        double dx = xi.x() - xj.x(), dy = xi.y() - xj.y(), dz = xi.z() - xj.z();
        bool shifted = false;
        if constexpr (kImages) {
          const Vec3& shift = L.image_shift[L.image_code[p]];
          dx = dx + shift.x(), dy = dy + shift.y(), dz = dz + shift.z();
          shifted = L.image_code[p] != 0;
          across[n_across] = p;
          across_first[n_across] = i;
        }
        const double radsum = ri + P.radius[j];
        const bool t = dx * dx + dy * dy + dz * dz < radsum * radsum;
        touching[n_touching] = p;
        touching_first[n_touching] = i;
        open[n_open] = p;
        n_touching += t && !shifted;
        n_across += t && shifted;
        n_open += !t;
      }
    };
    for (int i = lo; i < hi; ++i) {
      if constexpr (kPeriodic)
        if (L.row_has_image[i]) {
          classify(i, std::true_type{});
          continue;
        }
      classify(i, std::false_type{});
    }
    for (int k = 0; k < n_open; ++k) {
      const int p = open[k], j = L.second[p];
      if (L.has_history[p]) {
        L.shear[p].setZero();
        L.has_history[p] = 0;
      }
      if (j >= hi && j < n_mobile) L.shares[L.share_slot[p]] = PairList::Share{};
      if (record) L.force[p].setZero();
    }
    // The law on pairs list[0 .. n) (first particles firsts), a Pair's lanes at a time;
    // kShifted: each adds its image shift to its relative position.
    const auto lanes_over = [&](const std::vector<int>& list, const std::vector<int>& firsts, int n, auto shifted) {
      constexpr bool kShifted = decltype(shifted)::value;
      constexpr int kWidth = lanes_in<Pair>;
      using S = scalar_of<Pair>;
      for (int t = 0; t < n; t += kWidth) {
        const int valid = std::min(kWidth, n - t);
        int q[kWidth], ii[kWidth], jj[kWidth];  // the last pair repeats in the unused lanes
        for (int l = 0; l < kWidth; ++l) {
          const int k = t + std::min(l, valid - 1);
          q[l] = list[k];
          ii[l] = firsts[k];
          jj[l] = L.second[q[l]];
        }
        const PairGeometry<Pair> g = geometry<Pair, kShifted>(P, L, q, ii, jj);
        const Pair reff = g.ri * g.rj / (g.ri + g.rj);  // R* = R_i R_j / (R_i + R_j)
        const Pair sqrt_meff =                          // √m*, m* = m_i for a frozen j (1/m_j = 0)
            sqrt_of(S(1) / (gather<Pair>(P.inv_mass.data(), ii) + gather<Pair>(P.inv_mass.data(), jj)));
        V3<Pair> shear = gather<Pair>(L.shear.data(), q);
        const ContactForce<Pair> cf = Law::sphere(
            c, dt, update, g.delta, g.r, g.overlap, g.ri, g.rj, reff, sqrt_meff, gather<Pair>(P.v.data(), ii),
            gather<Pair>(P.v.data(), jj), gather<Pair>(P.omega.data(), ii), gather<Pair>(P.omega.data(), jj), shear);
        const auto breach = g.overlap > S(frac) * select(g.rj < g.ri, g.rj, g.ri);
        for (int l = 0; l < valid; ++l) {
          const int k = q[l], i = ii[l], j = jj[l];
          const Vec3 f = lane(cf.force, l);
          L.shear[k] = lane(shear, l);
          L.has_history[k] = 1;
          force[i] += f;
          torque[i] += lane(cf.torque_i, l);
          if (j < hi) {
            force[j] -= f;
            torque[j] += lane(cf.torque_j, l);
          } else if (j < n_mobile) {  // a crossing pair; a frozen j needs no share
            L.shares[L.share_slot[k]] = PairList::Share{-f, lane(cf.torque_j, l)};
          }
          if (record) L.force[k] = f;
          if (breach[l]) bad_pair = std::min<long long>(bad_pair, k);
        }
      }
    };
    lanes_over(touching, touching_first, n_touching, std::false_type{});
    if constexpr (kPeriodic) lanes_over(across, across_first, n_across, std::true_type{});
  }

  // The geometry of pairs q (first particles ii, second jj), in double, then in T: for FloatLanes
  // two Lanes halves, rounded; for Lanes the same operations, so the same bits, as the law's
  // scalar code. Inlined into pair_forces (flatten).
  template <class T, bool kShifted>
  static PairGeometry<T> geometry(const Particles& P, const PairList& L, const int* q, const int* ii, const int* jj) {
    if constexpr (std::is_same_v<T, Lanes>) {
      V3<Lanes> delta = gather(P.x.data(), ii) - gather(P.x.data(), jj);
      if constexpr (kShifted) {
        int code[kLanes];
        for (int l = 0; l < kLanes; ++l) code[l] = L.image_code[q[l]];
        delta = delta + gather(L.image_shift.data(), code);
      }
      const Lanes ri = gather(P.radius.data(), ii), rj = gather(P.radius.data(), jj);
      const Lanes r = sqrt_of(squared_norm(delta));
      return {delta, r, (ri + rj) - r, ri, rj};
    } else {
      static_assert(lanes_in<T> == 2 * kLanes);
      const PairGeometry<Lanes> lo = geometry<Lanes, kShifted>(P, L, q, ii, jj);
      const PairGeometry<Lanes> hi = geometry<Lanes, kShifted>(P, L, q + kLanes, ii + kLanes, jj + kLanes);
      return {{narrow(lo.delta.x, hi.delta.x), narrow(lo.delta.y, hi.delta.y), narrow(lo.delta.z, hi.delta.z)},
              narrow(lo.r, hi.r),
              narrow(lo.overlap, hi.overlap),
              narrow(lo.ri, hi.ri),
              narrow(lo.rj, hi.rj)};
    }
  }

  // Frozen pairs [lo, hi) (frozen_pair_list.hpp): the law on each, as for a touching pair,
  // the force kept only where the pair touches, and never applied.
  __attribute__((target_clones("avx512f", "avx2", "default"), flatten)) static void frozen_pair_forces(EngineState& s,
                                                                                                       std::size_t lo,
                                                                                                       std::size_t hi) {
    const Particles& P = s.particles;
    FrozenPairList& F = s.frozen_pairs;
    const V3<Lanes> zero{};
    for (std::size_t k0 = lo; k0 < hi; k0 += kLanes) {
      const int valid = static_cast<int>(std::min<std::size_t>(kLanes, hi - k0));
      int q[kLanes], ii[kLanes], jj[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        q[l] = static_cast<int>(k0) + std::min(l, valid - 1);
        ii[l] = F.first[q[l]];
        jj[l] = F.second[q[l]];
      }
      const V3<Lanes> delta = gather(P.x.data(), ii) - gather(P.x.data(), jj);
      const Lanes ri = gather(P.radius.data(), ii), rj = gather(P.radius.data(), jj);
      const Lanes r = sqrt_of(squared_norm(delta));
      V3<Lanes> shear = zero;
      const ContactForce<Lanes> cf =
          Law::sphere(s.law, s.config.time_step, true, delta, r, (ri + rj) - r, ri, rj, gather(F.reff.data(), q),
                      gather(F.sqrt_meff.data(), q), zero, zero, zero, zero, shear);
      const V3<Lanes> force = select(r < ri + rj, cf.force, zero);
      for (int l = 0; l < valid; ++l) F.force[q[l]] = lane(force, l);
    }
  }

  // The wall contacts of particles [lo, hi), kLanes at a time, like pair_forces: each
  // contact's force and torque on its particle, zero (and its history cleared) when it does
  // not touch.
  __attribute__((target_clones("avx512f", "avx2", "default"), flatten)) static void wall_forces(EngineState& s, int lo,
                                                                                                int hi, bool update,
                                                                                                long long& bad_wall) {
    const Particles& P = s.particles;
    WallContactList& W = s.wall_contacts;
    auto& samplers = s.samplers[omp_get_thread_num()];
    const V3<Lanes> zero{};
    const int end = W.row_start[hi];
    for (int k0 = W.row_start[lo]; k0 < end; k0 += kLanes) {
      const int valid = std::min(kLanes, end - k0);
      int q[kLanes], ii[kLanes];
      double distance[kLanes], overlap[kLanes], nx[kLanes], ny[kLanes], nz[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        q[l] = k0 + std::min(l, valid - 1);
        ii[l] = W.particle[q[l]];
        // A wall of a periodic scene is sampled in the box, where its field repeats.
        const WallSample ws =
            samplers[W.wall[q[l]]]->sample(kPeriodic ? s.config.periodic.wrapped(P.x[ii[l]]) : P.x[ii[l]]);
        distance[l] = ws.distance;
        overlap[l] = ws.resolved ? P.radius[ii[l]] - ws.distance : -1.0;
        nx[l] = ws.normal.x();
        ny[l] = ws.normal.y();
        nz[l] = ws.normal.z();
      }
      const V3<Lanes> n{lanes_of(nx), lanes_of(ny), lanes_of(nz)};
      const LaneMask touching = lanes_of(overlap) > 0.0;
      const Lanes ri = gather(P.radius.data(), ii);
      V3<Lanes> shear = gather(W.shear.data(), q);
      const ContactForce<Lanes> cf =
          Law::wall(s.law, s.config.time_step, update, n, lanes_of(distance), ri, sqrt_of(gather(P.mass.data(), ii)),
                    gather(P.v.data(), ii), gather(P.omega.data(), ii), shear);
      shear = select(touching, shear, zero);
      const V3<Lanes> force = select(touching, cf.force, zero);
      const V3<Lanes> torque = select(touching, cf.torque_i, zero);
      const LaneMask breach = touching & (lanes_of(overlap) > s.config.max_overlap_fraction * ri);
      for (int l = 0; l < valid; ++l) {
        const int k = k0 + l;
        W.overlap[k] = overlap[l];
        W.normal[k] = Vec3(nx[l], ny[l], nz[l]);
        W.shear[k] = lane(shear, l);
        W.force[k] = lane(force, l);
        W.torque[k] = lane(torque, l);
        if (breach[l]) bad_wall = std::min<long long>(bad_wall, k);
      }
    }
  }
};

}  // namespace tpms::dem
