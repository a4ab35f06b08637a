// Idealized vessel geometries written as SimVascular paths and contours, so
// that synthetic cases enter the pipeline through the same door as real
// segmentations (tunica-case). Contours of circular vessels are exact circles
// (sampled) on planes normal to the path. Dimensions and sketches of every
// kind: docs/idealized-cases.md.
#pragma once
#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "data/segmentation.hpp"

namespace tunica::geometry {

/// One generator parameter: name, default (CGS), dimension, help.
struct IdealizedParameter {
  std::string name;
  double value;
  Dimension dimension;
  std::string help;
};

/// The kinds tunica-case knows: straight-tube, curved-tube, t-junction,
/// abdominal-aorta, parallel-branches.
const std::vector<std::string>& idealized_kinds();
/// Parameters of `kind` with their documented defaults.
std::vector<IdealizedParameter> idealized_parameters(const std::string& kind);
/// Every parameter of `kind`: the defaults with `overrides` applied and
/// checked (unknown name or out-of-range value: InputError).
std::map<std::string, double> idealized_values(const std::string& kind,
                                               const std::map<std::string, double>& overrides);

/// Builds the branches of `kind`; `overrides` (name -> CGS value) replace
/// defaults; an unknown name is an InputError. The first branch is the
/// inlet branch; every other branch starts on its axis (inside it).
std::vector<data::Branch> make_idealized(const std::string& kind,
                                       const std::map<std::string, double>& overrides);

/// The analytic centre curve (lines and exact circular arcs) of `branch` of
/// `kind` ("" = the first branch), sampled every ~`step` cm, both ends included.
std::vector<Eigen::Vector3d> idealized_axis(const std::string& kind,
                                            const std::map<std::string, double>& overrides,
                                            const std::string& branch, double step);
/// Exact distance from `point` to that analytic centre curve.
double distance_to_axis(const std::string& kind, const std::map<std::string, double>& overrides,
                        const std::string& branch, const Eigen::Vector3d& point);

/// Scene wall model and wall thickness ratio delta a new case of `kind` gets.
std::string idealized_scene_wall(const std::string& kind);
double idealized_wall_delta(const std::string& kind, const std::map<std::string, double>& values);
/// The case.yaml of a new case of `kind` (all parameter values, with units).
std::string idealized_case_yaml(const std::string& kind,
                                const std::map<std::string, double>& overrides);

/// Generator parameters of a case's geometry section (geometry.parameters),
/// checked against `kind` (an unknown key is an InputError naming the file).
std::map<std::string, double> case_parameters(const ConfigNode& geometry, const std::string& kind);
/// The branches a case brings: generated when geometry.generator is set, else
/// read from its SimVascular project (geometry.project/paths/segmentations),
/// restricted to and ordered as geometry.branches when given.
std::vector<data::Branch> load_case_branches(const CaseConfig& config);
/// Registers <folder>/Paths/<branch>.pth and <folder>/Segmentations/<branch>.ctgr
/// of every branch in `out` and writes them (committed by the caller).
void write_branches(const std::string& folder, const std::vector<data::Branch>& branches,
                    OutputSet& out);

}  // namespace tunica::geometry
