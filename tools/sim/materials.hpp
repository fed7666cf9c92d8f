#pragma once
// Diffuse reflectivity (0..1) of the city's materials at the 905 nm these lidars use: typical values,
// brighter than in visible light for concrete and foliage.
namespace canyon::sim::material {

constexpr float kAsphalt = 0.12f;
constexpr float kPavement = 0.25f;         // sidewalk slabs and kerbs
constexpr float kConcrete = 0.30f;         // viaducts, flat corridor walls
constexpr float kFacadeDarkest = 0.10f;    // glass
constexpr float kFacadeBrightest = 0.50f;  // render, stone
constexpr float kFoliageDarkest = 0.40f;
constexpr float kFoliageBrightest = 0.60f;
constexpr float kBark = 0.30f;
constexpr float kMetal = 0.35f;  // poles
constexpr float kSignalHead = 0.50f;
constexpr float kPaintDarkest = 0.08f;    // black cars
constexpr float kPaintBrightest = 0.70f;  // white cars
constexpr float kBus = 0.40f;
constexpr float kTruck = 0.45f;
constexpr float kClothing = 0.35f;

}  // namespace canyon::sim::material
