// A DEM world over Box2D 2.4.1: bodies made from packing particles,
// boundary bodies, stepping with a blow-up guard, contact recording and
// queries. Box2D stays behind the pointer to the implementation.
//
// Each step: check the state (an injected NaN must never reach Box2D) ->
// b2World::Step -> check the state again (non-finite, flung or runaway bodies).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "rampart/dem/body.hpp"
#include "rampart/dem/contact_recorder.hpp"
#include "rampart/dem/run_status.hpp"
#include "rampart/dem/world_options.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::dem {

class World {
 public:
  // Throws std::invalid_argument with validate()'s message when the
  // options are invalid; callers holding case-file data validate first.
  explicit World(const WorldOptions& options = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldOptions& options() const;

  // --- bodies ---------------------------------------------------------
  // A dynamic body at the particle's position and angle: discs as one
  // circle, polygons of <= 8 vertices as one polygon, larger polygons as
  // several convex fixtures (split_convex_polygon). Restitution 0, polygon
  // radius = skin. Unrepresentable shapes (check_representable), a
  // non-finite pose, density <= 0 or friction < 0 give an error naming
  // the particle id; nothing is added then.
  BodyResult add_particle(const packing::Particle& particle, double density,
                          double friction);
  BodyResult add_box(const BoxDef& def);
  // A two-sided static segment (radius = skin).
  BodyResult add_static_edge(Vec2 a, Vec2 b, double friction);
  // Destroys the body; its id stays unused. Contacts with it end.
  void remove_body(BodyId body);

  // --- settings during a run ----------------------------------------
  // Kinematic or dynamic bodies; wakes the body.
  void set_velocity(BodyId body, Vec2 velocity, double angular_velocity = 0);
  // A force (N per m thickness) at a world point, for the next step only
  // (Box2D clears applied forces after every step); wakes the body.
  void apply_force(BodyId body, Vec2 force, Vec2 point);
  // Local friction of every fixture of one body (e.g. the wall's tan
  // delta_w); its existing contacts re-mix their friction.
  void set_friction(BodyId body, double friction);
  // Friction of every particle fixture; all existing contacts re-mix
  // (Box2D caches sqrt(f1 f2) per contact and would otherwise keep the
  // old value until the contact ends).
  void set_particle_friction(double friction);
  void set_gravity(double gravity);  // m/s2, downwards
  // The time step and solver iterations of the steps that follow (a
  // scene's set-up and its test may step differently; Box2D scales the
  // warm-started impulses by the ratio of the steps). Values must pass
  // WorldOptions::validate.
  void set_stepping(double dt, int velocity_iterations,
                    int position_iterations);
  double gravity() const;
  // Sleeping islands ignore gravity and friction changes until woken.
  void wake_all();
  // Box2D sleep on or off for the whole world (off wakes every body);
  // on only takes effect when WorldOptions::allow_sleeping is on.
  void set_sleeping_allowed(bool allowed);
  void set_recording(bool on);
  bool recording() const;

  // Makes Box2D's world again with the same bodies (ids, kinds, fixtures,
  // frictions, masses, poses, velocities; every body awake) and settings:
  // first every other body in id order, then the particles in vertical
  // strips `strip_width` m wide, left to right, bottom to top in each. A
  // world whose particles fell into place keeps its contacts wherever
  // the fall's churn left them in memory, and stepping it chases
  // pointers across all of them; made again, bodies, fixtures and (from
  // the next step) contacts sit in memory in the order the solver walks
  // the assembly (docs/benchmarks.md measures what it saves). The next
  // step starts without warm-started impulses (Box2D's solver then
  // builds them from zero, as for any new contact), so a scene compacts
  // before a stage that lets the assembly settle. Contact records are
  // rebuilt on demand.
  void compact(double strip_width);

  // --- stepping ------------------------------------------------------
  // One step, or `steps` steps stopping at the first blow-up. After a
  // blow-up the world refuses to step and returns the same status.
  RunStatus step();
  RunStatus run(long steps);
  long step_count() const;
  double time() const;  // s, the steps' dt summed

  // --- queries -------------------------------------------------------
  int body_count() const;  // ids in use or removed: ids are < body_count
  bool exists(BodyId body) const;
  BodyKind kind(BodyId body) const;
  int particle_id(BodyId body) const;           // the packing id, -1 if none
  std::vector<BodyId> particle_bodies() const;  // existing, in id order
  int fixture_count(BodyId body) const;

  Vec2 position(BodyId body) const;            // m; body origin (particle pose)
  Vec2 centre_of_mass(BodyId body) const;      // m, world
  double angle(BodyId body) const;             // rad
  Vec2 velocity(BodyId body) const;            // m/s of the centre of mass
  double angular_velocity(BodyId body) const;  // rad/s
  double mass(BodyId body) const;              // kg (per m thickness)
  double inertia(BodyId body) const;           // kg m2 about the centre
  bool awake(BodyId body) const;
  // Highest point of the body's shapes (m); the skin is not included.
  double top(BodyId body) const;
  // The body's shapes in world coordinates (m), one per fixture: a
  // polygon's vertices counter-clockwise, an edge's two ends, a circle as
  // a regular polygon of `circle_sides`; the skin is not included.
  std::vector<std::vector<Vec2>> outlines(BodyId body,
                                          int circle_sides = 32) const;
  // The local friction coefficient of the body's fixtures (all alike: the
  // setters set every fixture); 0 for a body without fixtures.
  double friction(BodyId body) const;

  // Translational + rotational, over dynamic bodies (J).
  double kinetic_energy() const;
  int awake_count() const;  // dynamic bodies (particles included) awake

  // First hit along the segment from `from` to `to`; nullopt when nothing
  // is hit or the segment has zero length (Box2D asserts on that).
  std::optional<RayHit> ray_cast(Vec2 from, Vec2 to,
                                 RayTarget target = RayTarget::kAnyBody) const;

  // The last step's contact record (empty when recording is off), built
  // from Box2D's contacts at the first call after a step and kept until
  // the next step: steps that nobody measures cost nothing extra.
  const ContactRecorder& contacts() const;
  // The same record restricted to the pairs `body` is in, built afresh
  // from that body's contacts only (cheap for a wall among thousands of
  // particles); valid until the next call.
  const ContactRecorder& contacts_of(BodyId body) const;
  // contacts_of(body).total_force(body).
  Vec2 contact_force(BodyId body) const;
  // Box2D contacts touching between two bodies, for tests (friction
  // actually used by the solver, fixture splitting).
  std::vector<FixtureContact> fixture_contacts(BodyId a, BodyId b) const;

  // Where the last step's time went inside Box2D (its own b2Profile, ms)
  // and how many fixture-pair contacts it kept (every pair of fixtures
  // whose enlarged AABBs overlap, touching or not): for benchmarks.
  struct StepProfile {
    double step = 0, collide = 0, solve = 0, solve_init = 0, solve_velocity = 0,
           solve_position = 0, broadphase = 0;
    int engine_contacts = 0;
  };
  StepProfile last_step_profile() const;

  // 64-bit FNV-1a hash of every existing body's id, position, angle and
  // linear and angular velocity (float bit patterns, id order).
  std::uint64_t state_hash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rampart::dem
