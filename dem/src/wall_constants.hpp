// Constants of the wall scene, shared by its options (wall_scene.cpp), its
// stages (wall_scene_stages.cpp) and its measurements
// (wall_measurements.cpp).
#pragma once

namespace rampart::dem::wall_detail {

// Condition A: mass of the dynamic wall / mass of the backfill. Large
// enough that the soil hardly accelerates it within a step; its velocity
// is re-imposed every step anyway (see move_wall).
inline constexpr double kWallMassRatio = 1000.0;
// Condition A: gap between the wall bottom and the base (m), above the
// skin sum so the heavy wall never rubs on the base.
inline constexpr double kWallClearance = 0.005;
// Zone next to the wall (particle sizes) and its rays (Li 2020, ch. 7).
inline constexpr double kZoneSizes = 4.0;
inline constexpr int kZoneRays = 15;
inline constexpr double kGlobalRaysPerSize = 3.0;
inline constexpr double kWallBaseSizes = 5.0;  // condition B
// A contact point this close to the wall face (m) is on the face: Box2D
// keeps touching shapes within the skins plus its 5 mm linear slop.
inline constexpr double kFaceTolerance = 0.02;

}  // namespace rampart::dem::wall_detail
