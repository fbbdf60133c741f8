// A frame of a DEM scene: the whole assembly at one moment of its test
// (the wall's motion, the biaxial's shearing), with what a viewer draws:
// every particle's outline and state, every contact between two bodies
// and every boundary body's outline. Plain structs, so a writer (the VTK
// files of compare/) needs nothing of Box2D.
//
// Definitions:
//  - outline: the particle's polygon in world coordinates (the core, the
//    skin not included), counter-clockwise; a disc as a regular 32-gon.
//  - stress: the particle's Love-Weber stress, compression positive,
//      sigma_ij = -(1 / A_p) sum_c l_i f_j,
//    l the branch vector from the particle's centre of mass to the
//    contact point, f the contact force on the particle, A_p the
//    particle's area (m2 per m depth, so the stress is in Pa). The
//    area-weighted mean over the particles is the biaxial's mean particle
//    stress (biaxial_measurements.hpp). Membrane forces act at the centre
//    of mass and add nothing.
//  - coordination: the bodies (particles and boundaries) touching the
//    particle with a non-zero normal force.
//  - a contact's state: open when it carries no normal force (the
//    manifold touches, the solver pushed nothing), sliding when the
//    tangential force has reached the friction limit, |T| >= (1 - 1e-2)
//    mu N with mu = sqrt(mu_a mu_b) as Box2D mixes it (b2MixFriction,
//    b2_contact.h; the last velocity iteration leaves |T| a little off mu
//    N), so a smooth contact carrying force always slides; sticking
//    otherwise.
#pragma once

#include <string>
#include <vector>

#include "rampart/dem/body.hpp"
#include "rampart/dem/tensors.hpp"

namespace rampart::dem {

struct FrameParticle {
  int id = 0;                   // packing particle id
  std::vector<Vec2> outline;    // m, world, counter-clockwise
  Vec2 centroid;                // m; pose origin (the shape's centroid)
  Vec2 velocity;                // m/s of the centre of mass
  double angular_velocity = 0;  // rad/s, counter-clockwise
  double angle = 0;             // rad, the pose's
  double rotation = 0;          // rad since the test started
  Vec2 displacement;            // m since the test started
  double area = 0;              // m2 (per m depth)
  Tensor2 stress;               // Pa, compression positive (above)
  int coordination = 0;
};

enum class ContactState { kSticking = 0, kSliding = 1, kOpen = 2 };

struct FrameContact {
  int a = 0;  // particle id, or the boundary's code (< 0)
  int b = 0;
  // The drawn line: from a's centroid to b's, a boundary's end at the
  // contact point (a wall's centre says nothing of where it is touched).
  Vec2 from, to;
  Vec2 point;                // m; mean of the contact points
  Vec2 normal;               // unit, from a to b
  double normal_force = 0;   // N per m, >= 0
  double tangent_force = 0;  // N per m, along (normal.y, -normal.x)
  double friction = 0;       // mu of the pair
  ContactState state = ContactState::kSticking;
};

struct FrameBoundary {
  int code = 0;      // as in the contacts (< 0)
  std::string name;  // "base", "wall", "platen", ...
  // m, world: one outline per fixture, a polygon's vertices
  // counter-clockwise or an edge's two ends.
  std::vector<std::vector<Vec2>> outlines;
  Vec2 velocity;  // m/s
  Vec2 force;     // N per m; the recorded contact forces on the body
};

struct AssemblyFrame {
  long step = 0;                         // steps since the test started
  double time = 0;                       // s since the test started
  double target = 0;                     // the d/H or axial strain asked for
  double reached = 0;                    // the d/H or axial strain of the state
  std::vector<FrameParticle> particles;  // in packing id order
  std::vector<FrameContact> contacts;    // by body pair
  std::vector<FrameBoundary> boundaries;
};

}  // namespace rampart::dem
