// SimVascular paths (.pth) and segmentations (.ctgr), read and written
// faithfully: element and attribute names as SimVascular writes them, every
// attribute kept (as text, in order) so a write-then-read gives back the same
// data. Both header variants are read: the older file with a separate
// <format version="1.0"/> element before <path>/<contourgroup>, and the newer
// one with version="1.0" on that element; the writer reproduces the variant
// that was read (HeaderStyle).
//
// Contour types: Circle, Ellipse, Polygon, SplinePolygon, TensionPolygon,
// Contour. The geometry Tunica uses is <contour_points> (the sampled closed
// contour in 3D); control points and the attributes are kept for writing.
#pragma once
#include <string>
#include <vector>

#include "data/segmentation.hpp"

namespace tunica::io {

/// Readers throw InputError (file + line or record) on malformed XML, missing
/// elements, non-numeric coordinates, a contour with fewer than 3 points.
data::Path read_pth(const std::string& file);
data::ContourGroup read_ctgr(const std::string& file);
/// Writers use 17 significant digits so reading back is exact.
void write_pth(const std::string& file, const data::Path& path);
void write_ctgr(const std::string& file, const data::ContourGroup& group);

/// Reads a SimVascular-style project: every .ctgr in `segmentations_dir`
/// (or only `names`, in that order), each matched with the .pth of
/// `paths_dir` whose name equals its path_name attribute. A ctgr whose
/// path_name matches no path is an InputError naming the ctgr file.
std::vector<data::Branch> read_project(const std::string& paths_dir,
                                 const std::string& segmentations_dir,
                                 const std::vector<std::string>& names = {});

}  // namespace tunica::io
