#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "pipeline/stage/Stage.h"
#include "sg/io/Diagnostic.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"

namespace hes::pipeline {

// Millilitres the closed triangle mesh encloses (the divergence theorem over its triangles).
double enclosedVolumeMl(const sg::Geometry& geometry);

// A liver model against the expert's mask: the mean, 95th percentile and largest distance of its
// surface to the marching cubes surface of the mask (made by the surface stage with its
// defaults), and both volumes, as the report's "truth" object:
// {file, mean_distance_mm, p95_distance_mm, max_distance_mm, volume_ml, volume_change_percent}.
// `progress` is asked whether to stop (it is a long step on a CT mask).
std::variant<nlohmann::json, sg::Diagnostic> compareWithTruth(const sg::Geometry& geometry,
                                                              const std::string& truthPath,
                                                              sg::Registry& registry,
                                                              ProgressSink& progress);

}  // namespace hes::pipeline
