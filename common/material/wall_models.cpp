#include "material/wall_models.hpp"

#include "material/goh.hpp"
#include "material/neo_hookean.hpp"

namespace tunica::material {

const std::vector<WallModel>& wall_models() {
  static const std::vector<WallModel> models = {
      {"neo-hookean", false, {"mu"}, &read_neo_hookean},
      {"goh", true, {"mu", "k1", "k2", "kappa", "kappa_ip", "kappa_op", "tension_only", "theta", "gamma"}, &read_goh},
  };
  return models;
}

std::vector<std::string> wall_model_names() {
  std::vector<std::string> names;
  for (const WallModel& m : wall_models()) names.push_back(m.name);
  return names;
}

const WallModel* find_wall_model(const std::string& name) {
  for (const WallModel& m : wall_models())
    if (m.name == name) return &m;
  return nullptr;
}

std::string read_scene_wall(const CaseConfig& config) {
  const ConfigNode s = config.section("scene");
  s.allow_only({"wall", "prestress", "outputs"});
  std::vector<std::string> choices = {"rigid"};
  for (const std::string& n : wall_model_names()) choices.push_back(n);
  return s.choice("wall", choices, "rigid");
}

bool scene_needs_fibres(const CaseConfig& config) {
  const WallModel* m = find_wall_model(read_scene_wall(config));
  return m && m->needs_fibres;
}

}  // namespace tunica::material
