#pragma once
// Training data for the c2g-HOF network, generated on the fly and reproducible from a seed: random workspaces with
// a deliberate share of narrow passages, a random free goal, Dijkstra labels, and configurations sampled uniformly,
// densely near C-obstacle boundaries and near the goal (paper, section 5).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "c2g/cmap/cmap.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

struct DatasetOptions {
  int image_side = 128;            // overhead image pixels per side (1 m x 1 m)
  int points = 512;                // labelled configurations per sample
  double narrow_share = 0.5;       // share of workspaces built around a narrow passage
  double clearance_penalty = 1.0;  // extra edge cost factor entering a cell next to a C-obstacle
  double extrude_max = 0.3;        // arm3: boxes are 1 to extrude_max / 0.05 layers of 5 cm high
  // Obstacle family: "rects" (1-4 rotated rectangles, the first models' data), "mixed" (each workspace draws
  // rects or shapes), "shapes" (discs, L-shapes, thin bars and small clutter, 1-8 of them, wider size range).
  std::string shapes = "rects";
};

// Throws InputError unless `shapes` names an obstacle family.
void check_shapes(const std::string& shapes);

// One training example: a workspace's C-map, a goal and labelled configurations.
struct Sample {
  CMap cmap;
  Config goal;
  std::vector<float> q;      // points x dof, radians
  std::vector<float> label;  // cost-to-go in radians
};

// Random overhead image (grey, 0 = obstacle, 255 = free) around the robot's base, from `rng`.
std::vector<uint8_t> random_workspace_image(const RobotModel& robot, int side, double narrow_share,
                                            std::mt19937_64& rng, const std::string& shapes = "rects");
Workspace random_workspace(const RobotModel& robot, const DatasetOptions& opt, std::mt19937_64& rng);

// Dijkstra with the clearance penalty used for training labels (penalty 0 gives the plain grid cost-to-go).
CostField clearance_dijkstra(const CMap& cmap, std::size_t goal, double penalty);

// A random collision-free configuration whose C-map cell lies in component `component` (-1: any); throws if none
// is found. Used for benchmark and test queries.
class PlanningScene;
Config random_free_config(const PlanningScene& scene, std::mt19937_64& rng, long component = -1);

// Sample number `index` of the stream seeded by `seed`: the same (seed, index) always gives the same sample.
// `workspace`, when given, receives the workspace the sample was drawn from. `tables` keeps the C-map table that
// every sample of the stream shares (cmap_builder.hpp; without it, each call reads it from the disk cache).
class CMapTables;
Sample make_sample(const RobotModel& robot, const DatasetOptions& opt, std::uint64_t seed, std::uint64_t index,
                   Workspace* workspace = nullptr, CMapTables* tables = nullptr);

}  // namespace c2g
