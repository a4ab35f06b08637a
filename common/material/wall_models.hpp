// The wall models Tunica knows, one table for every reader of a case: the
// material section (its keys and factory), the fibre stage (whether a model
// needs fibres) and tunica-config, which tells make the scene's stages
// (SCENE_FIBRES). A new model is its two files, one line of the table in
// wall_models.cpp, its test and its doc (docs/architecture.md 6).
// Tests: tests/material/test_material_config.cpp (WallModels).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "material/isochoric.hpp"

namespace tunica::material {

struct WallModel {
  std::string name;                ///< material.wall.model and scene.wall
  bool needs_fibres = false;       ///< fibres per quadrature point (centerlines, tunica-fiber)
  std::vector<std::string> keys;   ///< its keys of material.wall (beside model, density and the volumetric law)
  /// The isochoric energy from its keys; InputError naming a key out of range.
  std::unique_ptr<IsochoricModel> (*read)(const ConfigNode& wall);
};

/// Every model, in the order messages list them.
const std::vector<WallModel>& wall_models();
/// Their names.
std::vector<std::string> wall_model_names();
/// The model called `name`, or null.
const WallModel* find_wall_model(const std::string& name);

/// scene.wall of `config`: "rigid" or a wall model's name (InputError with
/// the closest name otherwise; default rigid).
std::string read_scene_wall(const CaseConfig& config);
/// Whether that scene's wall needs fibres.
bool scene_needs_fibres(const CaseConfig& config);

}  // namespace tunica::material
