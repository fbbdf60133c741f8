// Contact forces per body pair, read by the World from Box2D's contacts
// after a step (docs/methods/dem.md, contact record).
// Sign convention: for a pair (a, b) with a < b, `normal` is the unit
// vector from a towards b, `normal_force` >= 0 is the compressive force
// between them, `tangent_force` is the friction force along
// t = (normal.y, -normal.x), and `force_on_a` is the total force body a
// receives from body b, -(normal_force normal + tangent_force t); body b
// receives -force_on_a.
//
// Forces are Box2D's impulses / dt, summed over manifold points and over
// the fixture pairs of the same two bodies, so a polygon split into
// several fixtures has one record per neighbour. A contact whose island
// sleeps was not solved this step; it is reported with the impulses of
// its last solve (`held` = true), which for a resting island are its
// equilibrium forces.
#pragma once

#include <cstdint>
#include <vector>

#include "rampart/dem/body.hpp"

namespace rampart::dem {

struct PairContact {
  BodyId a = kNoBody;        // the lower id
  BodyId b = kNoBody;        // the higher id
  Vec2 normal;               // unit, from a to b (normal-force weighted)
  double normal_force = 0;   // N, >= 0
  double tangent_force = 0;  // N, along (normal.y, -normal.x)
  Vec2 force_on_a;           // N; force on a from b
  int point_begin = 0;       // this pair's points: points()[begin, +count)
  int point_count = 0;
  int fixture_contacts = 0;  // Box2D contacts merged into this record
  bool held = false;         // from a sleeping island's last solve
};

class ContactRecorder {
 public:
  // Pairs sorted by (a, b); valid until the next step.
  const std::vector<PairContact>& pairs() const { return pairs_; }
  // World contact points of all pairs (m).
  const std::vector<Vec2>& points() const { return points_; }
  // The record of a pair in either order, or nullptr.
  const PairContact* find(BodyId a, BodyId b) const;
  // Sum of the recorded contact forces on `body` (N).
  Vec2 total_force(BodyId body) const;
  // Per body id below `body_count`: number of distinct neighbours touching
  // it with non-zero normal force (the contact number).
  std::vector<int> contact_numbers(int body_count) const;

  // Filling, used by the World. begin_step clears the previous step;
  // add_fixture_contact takes one Box2D contact with `count` <= 2 manifold
  // points, its normal from `first` to `second` and its impulses;
  // end_step merges fixture contacts into pair records.
  void begin_step(double dt);
  void add_fixture_contact(BodyId first, BodyId second, Vec2 normal, int count,
                           const Vec2* points, const double* normal_impulses,
                           const double* tangent_impulses, bool held);
  void end_step();
  void clear();

 private:
  struct Raw {
    Vec2 normal;  // from a to b
    double normal_force = 0;
    double tangent_force = 0;
    Vec2 points[2];
    int count = 0;
    bool held = false;
  };

  double inverse_dt_ = 0.0;
  // Amortised: capacities are kept across steps. Sorting 16-byte
  // (key, index) pairs rather than the records keeps the merge cheap.
  std::vector<Raw> raw_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order_;   // (a<<32|b, i)
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted_;  // scratch
  std::vector<std::uint32_t> start_;  // per lower id: its first entry
  std::vector<PairContact> pairs_;
  std::vector<Vec2> points_;
};

}  // namespace rampart::dem
