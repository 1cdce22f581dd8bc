#pragma once
// The names the library's enums have in the JSON it writes, through nlohmann's enum mapping: a StopReason or a
// BackgroundRule converts to and from its name wherever a JSON value is built.
#include <curvesmooth/labels.hpp>
#include <curvesmooth/smooth.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace curvesmooth {

NLOHMANN_JSON_SERIALIZE_ENUM(StopReason, {
                                             {StopReason::Converged, "converged"},
                                             {StopReason::MinSize, "min_size"},
                                             {StopReason::MaxCycles, "max_cycles"},
                                             {StopReason::UniformMesh, "uniform_mesh"},
                                             {StopReason::Trivial, "trivial"},
                                             {StopReason::VertexBudget, "vertex_budget"},
                                         })

NLOHMANN_JSON_SERIALIZE_ENUM(BackgroundRule, {
                                                 {BackgroundRule::TouchingGroups, "touching_groups"},
                                                 {BackgroundRule::OwnLevelSet, "own_level_set"},
                                                 {BackgroundRule::Complement, "complement"},
                                             })

/// The stop reason's name, for text that is not JSON (the benches' tables).
inline std::string stop_name(StopReason stop) { return nlohmann::json(stop).get<std::string>(); }

}  // namespace curvesmooth
