#include "rampart/dem/contact_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace rampart::dem {

void ContactRecorder::clear() {
  raw_.clear();
  order_.clear();
  pairs_.clear();
  points_.clear();
}

void ContactRecorder::begin_step(double dt) {
  inverse_dt_ = 1.0 / dt;
  clear();
}

void ContactRecorder::add_fixture_contact(
    BodyId first, BodyId second, Vec2 normal, int count, const Vec2* points,
    const double* normal_impulses, const double* tangent_impulses, bool held) {
  Raw r;
  // Orient from the lower id. Flipping the normal flips the tangent too,
  // so the impulse scalars keep their meaning.
  BodyId a = first, b = second;
  if (a > b) {
    std::swap(a, b);
    normal = -1.0 * normal;
  }
  const std::uint64_t key =
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
      static_cast<std::uint32_t>(b);
  // The index breaks ties in arrival order, so sums are deterministic.
  order_.emplace_back(key, static_cast<std::uint32_t>(raw_.size()));
  r.normal = normal;
  r.count = std::min(count, 2);
  for (int i = 0; i < r.count; ++i) {
    r.normal_force += normal_impulses[i] * inverse_dt_;
    r.tangent_force += tangent_impulses[i] * inverse_dt_;
    r.points[i] = points[i];
  }
  r.held = held;
  raw_.push_back(r);
}

void ContactRecorder::end_step() {
  // Group by pair: a counting sort on the lower id, then an insertion sort
  // on the higher id within each (small) group, arrival order breaking
  // ties. Linear in the contacts, where a comparison sort of all of them
  // was the largest part of the recorder's cost.
  std::uint32_t bodies = 0;
  for (const auto& [key, index] : order_)
    bodies = std::max(bodies, static_cast<std::uint32_t>(key >> 32) + 1);
  start_.assign(bodies + 1, 0);
  for (const auto& [key, index] : order_) ++start_[(key >> 32) + 1];
  for (std::uint32_t a = 0; a < bodies; ++a) start_[a + 1] += start_[a];
  sorted_.resize(order_.size());
  for (const auto& entry : order_) sorted_[start_[entry.first >> 32]++] = entry;
  for (std::uint32_t a = bodies; a > 0; --a) start_[a] = start_[a - 1];
  start_[0] = 0;
  for (std::uint32_t a = 0; a < bodies; ++a) {
    auto* first = sorted_.data() + start_[a];
    auto* last = sorted_.data() + start_[a + 1];
    for (auto* i = first + 1; i < last; ++i)
      for (auto* j = i; j > first && *j < *(j - 1); --j)
        std::swap(*j, *(j - 1));
  }
  order_.swap(sorted_);
  pairs_.clear();
  points_.clear();
  for (std::size_t i = 0; i < order_.size();) {
    const std::uint64_t key = order_[i].first;
    PairContact pc;
    pc.a = static_cast<BodyId>(key >> 32);
    pc.b = static_cast<BodyId>(key & 0xffffffffu);
    pc.point_begin = static_cast<int>(points_.size());
    Vec2 weighted{};
    for (; i < order_.size() && order_[i].first == key; ++i) {
      const Raw& r = raw_[order_[i].second];
      const Vec2 t{r.normal.y, -r.normal.x};
      pc.normal_force += r.normal_force;
      pc.tangent_force += r.tangent_force;
      pc.force_on_a =
          pc.force_on_a - (r.normal_force * r.normal) - (r.tangent_force * t);
      weighted = weighted + r.normal_force * r.normal;
      if (pc.fixture_contacts == 0) pc.normal = r.normal;
      for (int k = 0; k < r.count; ++k) points_.push_back(r.points[k]);
      pc.held = pc.held || r.held;
      ++pc.fixture_contacts;
    }
    if (pc.fixture_contacts > 1) {
      const double len = length(weighted);
      if (len > 0.0) pc.normal = (1.0 / len) * weighted;
    }
    pc.point_count = static_cast<int>(points_.size()) - pc.point_begin;
    pairs_.push_back(pc);
  }
}

const PairContact* ContactRecorder::find(BodyId a, BodyId b) const {
  if (a > b) std::swap(a, b);
  auto it = std::lower_bound(
      pairs_.begin(), pairs_.end(), std::pair{a, b},
      [](const PairContact& p, const std::pair<BodyId, BodyId>& k) {
        return p.a != k.first ? p.a < k.first : p.b < k.second;
      });
  if (it == pairs_.end() || it->a != a || it->b != b) return nullptr;
  return &*it;
}

Vec2 ContactRecorder::total_force(BodyId body) const {
  Vec2 f{};
  for (const PairContact& p : pairs_) {
    if (p.a == body) f = f + p.force_on_a;
    if (p.b == body) f = f - p.force_on_a;
  }
  return f;
}

std::vector<int> ContactRecorder::contact_numbers(int body_count) const {
  std::vector<int> z(static_cast<std::size_t>(std::max(body_count, 0)), 0);
  for (const PairContact& p : pairs_) {
    if (!(p.normal_force > 0.0)) continue;
    if (p.a < body_count) ++z[p.a];
    if (p.b < body_count) ++z[p.b];
  }
  return z;
}

}  // namespace rampart::dem
